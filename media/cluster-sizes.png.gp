# magrains plot: cluster-size distribution
set terminal pngcairo size 2067,1519 enhanced font 'DejaVu Sans,9' fontscale 3.125 linewidth 3.125 pointscale 3.125
set output 'cluster-sizes.png'
set multiplot title 'The clean model: Fraction of grains in clusters of size s (mean over seeds), one curve per'."\n".'μ_1/μ_2'
set logscale x
set xrange [0.8:300]
set grid
set key off
set yrange [0:0.9]
set ytics 0.2
set origin 0,0.63297
set size 0.25,0.27216
unset xlabel
set ylabel 'grain fraction'
set title 'DD · φ_1/φ_2 = 0.053'
plot 'cluster-sizes.dat' index 0 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 1 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 2 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 3 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 4 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set origin 0.25,0.63297
set size 0.25,0.27216
unset xlabel
unset ylabel
set title 'TT · φ_1/φ_2 = 0.053'
plot 'cluster-sizes.dat' index 5 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 6 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 7 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 8 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 9 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set origin 0.5,0.63297
set size 0.25,0.27216
unset xlabel
unset ylabel
set title 'DT · φ_1/φ_2 = 0.053'
plot 'cluster-sizes.dat' index 10 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 11 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 12 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 13 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 14 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set origin 0.75,0.63297
set size 0.25,0.27216
unset xlabel
unset ylabel
set title 'TD · φ_1/φ_2 = 0.053'
plot 'cluster-sizes.dat' index 15 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 16 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 17 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 18 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 19 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set yrange [0:0.3]
set ytics 0.1
set origin 0,0.36081
set size 0.25,0.27216
unset xlabel
set ylabel 'grain fraction'
set title 'DD · φ_1/φ_2 = 0.333'
plot 'cluster-sizes.dat' index 20 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 21 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 22 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 23 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 24 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set origin 0.25,0.36081
set size 0.25,0.27216
unset xlabel
unset ylabel
set title 'TT · φ_1/φ_2 = 0.333'
plot 'cluster-sizes.dat' index 25 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 26 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 27 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 28 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 29 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set origin 0.5,0.36081
set size 0.25,0.27216
unset xlabel
unset ylabel
set title 'DT · φ_1/φ_2 = 0.333'
plot 'cluster-sizes.dat' index 30 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 31 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 32 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 33 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 34 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set origin 0.75,0.36081
set size 0.25,0.27216
unset xlabel
unset ylabel
set title 'TD · φ_1/φ_2 = 0.333'
plot 'cluster-sizes.dat' index 35 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 36 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 37 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 38 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 39 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set yrange [0:0.2]
set ytics 0.05
set origin 0,0.088647
set size 0.25,0.27216
set xlabel 'cluster size s (grains)'
set ylabel 'grain fraction'
set title 'DD · φ_1/φ_2 = 1'
plot 'cluster-sizes.dat' index 40 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 41 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 42 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 43 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 44 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set origin 0.25,0.088647
set size 0.25,0.27216
set xlabel 'cluster size s (grains)'
unset ylabel
set title 'TT · φ_1/φ_2 = 1'
plot 'cluster-sizes.dat' index 45 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 46 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 47 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 48 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 49 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set origin 0.5,0.088647
set size 0.25,0.27216
set xlabel 'cluster size s (grains)'
unset ylabel
set title 'DT · φ_1/φ_2 = 1'
plot 'cluster-sizes.dat' index 50 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 51 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 52 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 53 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 54 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set origin 0.75,0.088647
set size 0.25,0.27216
set xlabel 'cluster size s (grains)'
unset ylabel
set title 'TD · φ_1/φ_2 = 1'
plot 'cluster-sizes.dat' index 55 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 56 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 57 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 58 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 59 using 1:2 with linespoints lw 1.2 ps 0.35 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set origin 0,0
set size 1,0.088647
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
plot NaN with linespoints lw 1.2 ps 0.35 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     NaN with linespoints lw 1.2 ps 0.35 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     NaN with linespoints lw 1.2 ps 0.35 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     NaN with linespoints lw 1.2 ps 0.35 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     NaN with linespoints lw 1.2 ps 0.35 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
unset multiplot
