# magrains plot: cluster-size distribution
set terminal pngcairo size 1580,960 enhanced font 'DejaVu Sans,10'
set output 'cluster-sizes.png'
set multiplot layout 3,4 title 'The clean model: Fraction of grains in clusters of size s (mean over seeds), one curve per μ_1/μ_2'
set logscale x
set xrange [0.8:300]
set grid
set xlabel 'cluster size s (grains)'
set ylabel 'grain fraction'
set yrange [0:0.9]
set title 'DD (disk + disk), φ_1/φ_2 = 0.053'
set key top right font ',9' opaque
plot 'cluster-sizes.dat' index 0 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 1 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 2 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 3 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 4 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set title 'TT (triangle + triangle), φ_1/φ_2 = 0.053'
set key off
plot 'cluster-sizes.dat' index 5 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 6 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 7 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 8 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 9 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set title 'DT (disk + triangle), φ_1/φ_2 = 0.053'
set key off
plot 'cluster-sizes.dat' index 10 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 11 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 12 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 13 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 14 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set title 'TD (triangle + disk), φ_1/φ_2 = 0.053'
set key off
plot 'cluster-sizes.dat' index 15 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 16 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 17 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 18 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 19 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set yrange [0:0.3]
set title 'DD (disk + disk), φ_1/φ_2 = 0.333'
set key off
plot 'cluster-sizes.dat' index 20 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 21 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 22 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 23 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 24 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set title 'TT (triangle + triangle), φ_1/φ_2 = 0.333'
set key off
plot 'cluster-sizes.dat' index 25 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 26 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 27 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 28 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 29 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set title 'DT (disk + triangle), φ_1/φ_2 = 0.333'
set key off
plot 'cluster-sizes.dat' index 30 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 31 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 32 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 33 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 34 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set title 'TD (triangle + disk), φ_1/φ_2 = 0.333'
set key off
plot 'cluster-sizes.dat' index 35 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 36 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 37 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 38 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 39 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set yrange [0:0.2]
set title 'DD (disk + disk), φ_1/φ_2 = 1.00'
set key off
plot 'cluster-sizes.dat' index 40 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 41 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 42 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 43 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 44 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set title 'TT (triangle + triangle), φ_1/φ_2 = 1.00'
set key off
plot 'cluster-sizes.dat' index 45 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 46 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 47 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 48 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 49 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set title 'DT (disk + triangle), φ_1/φ_2 = 1.00'
set key off
plot 'cluster-sizes.dat' index 50 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 51 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 52 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 53 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 54 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
set title 'TD (triangle + disk), φ_1/φ_2 = 1.00'
set key off
plot 'cluster-sizes.dat' index 55 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#262626' pt 6 dt 1 title 'μ_1/μ_2 = 1', \
     'cluster-sizes.dat' index 56 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#444444' pt 4 dt (10,5) title 'μ_1/μ_2 = 2', \
     'cluster-sizes.dat' index 57 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#646464' pt 8 dt (2,4) title 'μ_1/μ_2 = 3', \
     'cluster-sizes.dat' index 58 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#878787' pt 12 dt (10,4,2,4) title 'μ_1/μ_2 = 4', \
     'cluster-sizes.dat' index 59 using 1:2 with linespoints ps 0.6 lw 1.5 lc rgb '#ABABAB' pt 10 dt (18,6) title 'μ_1/μ_2 = 5'
unset multiplot
