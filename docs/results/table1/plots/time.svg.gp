set terminal svg size 960,420 dynamic font 'sans,12' background '#ffffff'
set output 'docs/results/table1/plots/time.svg'
set datafile separator '\t'
set key outside right top noenhanced
set grid ytics
set style fill solid 0.85 border -1
set xtics noenhanced
set style data histogram
set style histogram rowstacked
set yrange [0:*]
set ylabel 'wall time per run (s)'
plot 'docs/results/table1/plots/time.tsv' using 2:xtic(1) title 'motion', '' using 3 title 'observing', '' using 4 title 'role calls', '' using 5 title 'other'
