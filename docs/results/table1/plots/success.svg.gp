set terminal svg size 960,420 dynamic font 'sans,12' background '#ffffff'
set output 'docs/results/table1/plots/success.svg'
set datafile separator '\t'
set key outside right top noenhanced
set grid ytics
set style fill solid 0.85 border -1
set xtics noenhanced
set yrange [0:105]
set xrange [-0.6:*]
set offsets 0, 0.6, 0, 0
set boxwidth 0.160 absolute
set ylabel 'success (%), Wilson 95 % interval'
plot 'docs/results/table1/plots/success.tsv' using 0:(NaN):xtic(1) notitle, '' using ($0-0.320):2 with boxes lc 1 title 'replan', '' using ($0-0.320):2:3:4 with yerrorbars lc rgb '#333333' pt 0 ps 0 notitle, '' using ($0-0.160):5 with boxes lc 2 title 'no-verifier', '' using ($0-0.160):5:6:7 with yerrorbars lc rgb '#333333' pt 0 ps 0 notitle, '' using ($0+0.000):8 with boxes lc 3 title 'no-perceiver', '' using ($0+0.000):8:9:10 with yerrorbars lc rgb '#333333' pt 0 ps 0 notitle, '' using ($0+0.160):11 with boxes lc 4 title 'no-replan', '' using ($0+0.160):11:12:13 with yerrorbars lc rgb '#333333' pt 0 ps 0 notitle, '' using ($0+0.320):14 with boxes lc 5 title 'l2r', '' using ($0+0.320):14:15:16 with yerrorbars lc rgb '#333333' pt 0 ps 0 notitle
