# What kinds of household things afford, by category (the catalogue's `category` field).
# Affordances the reasoner knows:
#   container        holds objects and can hide them from view
#   articulated      has parts that open (doors, drawers, lids), opened by a handle
#   movable          can be picked up, carried and pushed away
#   heavy            heavy enough to press a pressure sensor
#   actuator         is actuated (pulled, pressed, turned) and may unlock something
#   pressure_sensor  is pressed by a heavy object lying on it and may unlock something
#   support          other objects can be put on top of it
# `synonyms` are other nouns people use for the same kind of thing; `similar` are nouns people
# use loosely for it ("the box" for a cube), which a name may be grounded through but which do
# not make it that kind.
categories:
  cabinet:      {affords: [container, articulated], synonyms: [cupboard, closet, wardrobe, locker], similar: [dresser]}
  drawer:       {affords: [container, articulated]}
  fridge:       {affords: [container, articulated], synonyms: [refrigerator, freezer]}
  oven:         {affords: [container, articulated]}
  microwave:    {affords: [container, articulated], synonyms: [microwave oven], similar: [oven]}
  dishwasher:   {affords: [container, articulated]}
  washing_machine: {affords: [container, articulated], synonyms: [washer]}
  safe:         {affords: [container, articulated]}
  chest:        {affords: [container, articulated], synonyms: [trunk]}
  box:          {affords: [container, movable], synonyms: [carton]}
  crate:        {affords: [container, support], similar: [box, bin, container, basket, tray]}
  bin:          {affords: [container], synonyms: [trash can, rubbish bin, waste basket, dustbin]}
  basket:       {affords: [container, movable]}
  bucket:       {affords: [container, movable], synonyms: [pail]}
  bowl:         {affords: [container, movable, support]}
  pot:          {affords: [container, movable], synonyms: [saucepan]}
  pan:          {affords: [container, movable, support], synonyms: [frying pan, skillet]}
  jar:          {affords: [container, movable]}
  mug:          {affords: [container, movable], synonyms: [cup]}
  glass:        {affords: [container, movable], synonyms: [tumbler]}
  bottle:       {affords: [movable]}
  can:          {affords: [movable], synonyms: [tin]}
  kettle:       {affords: [movable], synonyms: [teapot], similar: [pot, jug]}
  plate:        {affords: [movable, support], synonyms: [dish]}
  tray:         {affords: [movable, support]}
  shelf:        {affords: [support]}
  table:        {affords: [support], synonyms: [desk]}
  counter:      {affords: [support], synonyms: [countertop, worktop, bench]}
  stool:        {affords: [support, movable]}
  cube:         {affords: [movable], synonyms: [dice], similar: [block, box, brick]}
  block:        {affords: [movable], synonyms: [bar, plank, beam, brick, stick], similar: [rod, board]}
  weight:       {affords: [movable, heavy], synonyms: [dumbbell, counterweight, mass]}
  ball:         {affords: [movable], synonyms: [sphere]}
  apple:        {affords: [movable], synonyms: [fruit]}
  lemon:        {affords: [movable], synonyms: [fruit]}
  orange:       {affords: [movable], synonyms: [fruit]}
  banana:       {affords: [movable], synonyms: [fruit]}
  pear:         {affords: [movable], synonyms: [fruit]}
  potato:       {affords: [movable], synonyms: [vegetable]}
  carrot:       {affords: [movable], synonyms: [vegetable]}
  egg:          {affords: [movable]}
  bread:        {affords: [movable], synonyms: [loaf]}
  spoon:        {affords: [movable], synonyms: [utensil]}
  fork:         {affords: [movable], synonyms: [utensil]}
  knife:        {affords: [movable], synonyms: [utensil]}
  spatula:      {affords: [movable], synonyms: [utensil]}
  sponge:       {affords: [movable]}
  towel:        {affords: [movable], synonyms: [cloth, rag]}
  book:         {affords: [movable, support]}
  phone:        {affords: [movable]}
  remote:       {affords: [movable], synonyms: [remote control]}
  toy:          {affords: [movable]}
  brick:        {affords: [movable, heavy]}
  dumbbell:     {affords: [movable, heavy]}
  lever:        {affords: [actuator, articulated], synonyms: [pull lever], similar: [switch]}
  switch:       {affords: [actuator, articulated], synonyms: [toggle, light switch]}
  button:       {affords: [actuator], synonyms: [push button, key]}
  knob:         {affords: [actuator, articulated], synonyms: [dial]}
  valve:        {affords: [actuator, articulated], synonyms: [tap, faucet]}
  sensor:       {affords: [pressure_sensor, support], synonyms: [sensor pad, pad, scale, pressure plate, pressure sensor, weight sensor], similar: [plate, mat]}
  scale:        {affords: [pressure_sensor, support], synonyms: [weighing scale]}
  door:         {affords: [articulated]}
  lid:          {affords: [articulated]}
