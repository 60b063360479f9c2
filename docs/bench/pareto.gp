set terminal pngcairo size 1100,700 font 'DejaVu Sans,11'
set output 'docs/bench/.pareto.png.tmp'
set datafile separator ','
set key off
set grid
set logscale x
set yrange [0:*]
set xlabel 'CPU seconds per simulated second (median, one core)'
set ylabel '|<k_1> - <k_1>_{ref}| (bars: standard error)'
set title 'magrains: speed against error, DD, {/Symbol m}_1/{/Symbol m}_2 = 5, {/Symbol f}_1/{/Symbol f}_2 = 1, 8 seeds per variant'
plot 'docs/bench/speed-vs-error.csv' every ::1 using 4:(abs($9)):10 with yerrorbars pt 7 ps 1.2 lc rgb '#0072B2', '' every ::1 using 4:(abs($9)):1 with labels offset 1,0.6 left font ',9'
