# magrains bench: draws pareto.png; paths are relative to where it ran
set terminal pngcairo size 1400,620 font 'DejaVu Sans,11'
set output 'docs/bench/pareto.png'
set multiplot layout 1,2 title 'magrains bench: speed against error, DD, {/Symbol m}_1/{/Symbol m}_2 = 5, {/Symbol f}_1/{/Symbol f}_2 = 1, 20 seeds per variant'
set key off
set grid
set logscale x
set xlabel 'CPU seconds per simulated second (median, one core)'
set title '(a) worst probe error (force sum, two-body contact time, sliding distance); line: Pareto front'
set logscale y
set ylabel 'relative error'
plot 'docs/bench/pareto.dat' using 1:($6 > 0 ? $2 : 1/0) smooth unique with lines lw 2 lc rgb '#D55E00', 'docs/bench/pareto.dat' using 1:2 with points pt 7 ps 1.2 lc rgb '#0072B2', 'docs/bench/pareto.dat' using 1:($6 > 0 ? $2 : 1/0):8 with labels offset 0.8,0.6 left font ',9'
set title '(b) final <k_1> against the reference (bars: standard error); named: p < 0.05'
unset logscale y
set yrange [0:*]
set ylabel '|<k_1> - <k_1>_{ref}|'
plot 'docs/bench/pareto.dat' using 1:3:4 with yerrorbars pt 7 ps 1.2 lc rgb '#0072B2', 'docs/bench/pareto.dat' using 1:($7 > 0 ? $3 : 1/0):8 with labels offset 0.8,0.6 left font ',9'
unset multiplot
