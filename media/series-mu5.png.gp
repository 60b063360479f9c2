# magrains plot: time series of sweep points over their seeds (regenerate with `gnuplot <this file>`)
set terminal pngcairo size 2067,1726 enhanced font 'DejaVu Sans,9' fontscale 3.125 linewidth 3.125 pointscale 3.125
set output 'series-mu5.png'
set multiplot title 'Measured over time: mean of 8 seeds per point (shaded: ± 1 standard error of the mean)'
set grid
set key off
set style fill transparent solid 0.15 noborder
set origin 0,0.52601
set size 0.5,0.41923
unset xlabel
set ylabel '⟨k_1⟩'
set ylabel '⟨k_1⟩'
set title 'Mean contacts of a type-1 grain ⟨k_1⟩'
unset logscale y
set format y '% h'
plot 'series-mu5.dat' index 0 using 1:3:4 with filledcurves lc rgb '#000000' notitle, \
     'series-mu5.dat' index 0 using 1:2 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#000000' pt 7 dt 1 notitle, \
     'series-mu5.dat' index 1 using 1:3:4 with filledcurves lc rgb '#882255' notitle, \
     'series-mu5.dat' index 1 using 1:2 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#882255' pt 5 dt (10,5) notitle, \
     'series-mu5.dat' index 2 using 1:3:4 with filledcurves lc rgb '#228833' notitle, \
     'series-mu5.dat' index 2 using 1:2 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#228833' pt 9 dt (2,4) notitle, \
     'series-mu5.dat' index 3 using 1:3:4 with filledcurves lc rgb '#DDAA33' notitle, \
     'series-mu5.dat' index 3 using 1:2 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) notitle
set origin 0.5,0.52601
set size 0.5,0.41923
unset xlabel
unset ylabel
set ylabel 'count'
set title 'Clusters of two or more'
unset logscale y
set format y '% h'
plot 'series-mu5.dat' index 0 using 1:6:7 with filledcurves lc rgb '#000000' notitle, \
     'series-mu5.dat' index 0 using 1:5 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#000000' pt 7 dt 1 notitle, \
     'series-mu5.dat' index 1 using 1:6:7 with filledcurves lc rgb '#882255' notitle, \
     'series-mu5.dat' index 1 using 1:5 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#882255' pt 5 dt (10,5) notitle, \
     'series-mu5.dat' index 2 using 1:6:7 with filledcurves lc rgb '#228833' notitle, \
     'series-mu5.dat' index 2 using 1:5 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#228833' pt 9 dt (2,4) notitle, \
     'series-mu5.dat' index 3 using 1:6:7 with filledcurves lc rgb '#DDAA33' notitle, \
     'series-mu5.dat' index 3 using 1:5 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) notitle
set origin 0,0.10678
set size 0.5,0.41923
set xlabel 't (s)'
set ylabel 'grains'
set ylabel 'grains'
set title 'Largest cluster'
unset logscale y
set format y '% h'
plot 'series-mu5.dat' index 0 using 1:9:10 with filledcurves lc rgb '#000000' notitle, \
     'series-mu5.dat' index 0 using 1:8 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#000000' pt 7 dt 1 notitle, \
     'series-mu5.dat' index 1 using 1:9:10 with filledcurves lc rgb '#882255' notitle, \
     'series-mu5.dat' index 1 using 1:8 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#882255' pt 5 dt (10,5) notitle, \
     'series-mu5.dat' index 2 using 1:9:10 with filledcurves lc rgb '#228833' notitle, \
     'series-mu5.dat' index 2 using 1:8 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#228833' pt 9 dt (2,4) notitle, \
     'series-mu5.dat' index 3 using 1:9:10 with filledcurves lc rgb '#DDAA33' notitle, \
     'series-mu5.dat' index 3 using 1:8 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) notitle
set origin 0.5,0.10678
set size 0.5,0.41923
set xlabel 't (s)'
unset ylabel
set ylabel 'E_{kin} (F_w d)'
set title 'Kinetic energy'
set logscale y
set format y '10^{%L}'
plot 'series-mu5.dat' index 0 using 1:12:13 with filledcurves lc rgb '#000000' notitle, \
     'series-mu5.dat' index 0 using 1:11 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#000000' pt 7 dt 1 notitle, \
     'series-mu5.dat' index 1 using 1:12:13 with filledcurves lc rgb '#882255' notitle, \
     'series-mu5.dat' index 1 using 1:11 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#882255' pt 5 dt (10,5) notitle, \
     'series-mu5.dat' index 2 using 1:12:13 with filledcurves lc rgb '#228833' notitle, \
     'series-mu5.dat' index 2 using 1:11 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#228833' pt 9 dt (2,4) notitle, \
     'series-mu5.dat' index 3 using 1:12:13 with filledcurves lc rgb '#DDAA33' notitle, \
     'series-mu5.dat' index 3 using 1:11 with linespoints pointinterval 20 ps 0.4 lw 1.5 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) notitle
set origin 0,0
set size 1,0.10678
set key center center horizontal maxcols 3 samplen 2.5 width 1
unset border
unset tics
unset xlabel
unset ylabel
unset grid
unset title
unset logscale
set xrange [0:1]
set yrange [0:1]
set key title 'μ_{1}/μ_{2} = 5, φ_{1}/φ_{2} = 1'
plot NaN with linespoints lw 1.5 ps 0.5 lc rgb '#000000' pt 7 dt 1 title 'DD (disk + disk)', \
     NaN with linespoints lw 1.5 ps 0.5 lc rgb '#882255' pt 5 dt (10,5) title 'TT (triangle + triangle)', \
     NaN with linespoints lw 1.5 ps 0.5 lc rgb '#228833' pt 9 dt (2,4) title 'DT (disk + triangle)', \
     NaN with linespoints lw 1.5 ps 0.5 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) title 'TD (triangle + disk)'
unset multiplot
