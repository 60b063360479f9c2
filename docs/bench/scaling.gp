# magrains bench-scaling: draws scaling.png
set terminal pngcairo size 900,620 font 'DejaVu Sans,11'
set output 'docs/bench/scaling.png'
set title 'magrains bench-scaling: cost of a step against N (DD, {/Symbol m}_1/{/Symbol m}_2 = 5, packing of the paper)'
set logscale xy
set grid
set key top left font ',9'
set xlabel 'grains N'
set ylabel 'CPU microseconds per step'
set xrange [200:15000]
lin(x) = 167.628 * x / 300
plot 'docs/bench/scaling.dat' index 0 using 1:2 with linespoints pt 7 lw 2 lc rgb '#0072B2' title 'exact sum: step', 'docs/bench/scaling.dat' index 0 using 1:4 with linespoints pt 6 dt 2 lc rgb '#0072B2' title 'exact sum: dipole part', 'docs/bench/scaling.dat' index 1 using 1:2 with linespoints pt 5 lw 2 lc rgb '#D55E00' title 'cutoff 6 d + cell list: step', 'docs/bench/scaling.dat' index 1 using 1:4 with linespoints pt 4 dt 2 lc rgb '#D55E00' title 'cutoff 6 d + cell list: dipole part', 'docs/bench/scaling.dat' index 1 using 1:3 with linespoints pt 3 dt 3 lc rgb '#D55E00' title 'cutoff 6 d + cell list: Box2D part', 'docs/bench/scaling.dat' index 2 using 1:2 with linespoints pt 5 lw 2 lc rgb '#009E73' title 'cutoff 8 d + cell list: step', 'docs/bench/scaling.dat' index 2 using 1:4 with linespoints pt 4 dt 2 lc rgb '#009E73' title 'cutoff 8 d + cell list: dipole part', 'docs/bench/scaling.dat' index 2 using 1:3 with linespoints pt 3 dt 3 lc rgb '#009E73' title 'cutoff 8 d + cell list: Box2D part', lin(x) with lines dt 4 lc rgb '#777777' title 'linear from the 300-grain step'
