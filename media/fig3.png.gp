# magrains plot: Figure 3 (regenerate the figure with `gnuplot <this file>`)
set terminal pngcairo size 2067,914 enhanced font 'DejaVu Sans,9' fontscale 3.125 linewidth 3.125 pointscale 3.125
set output 'fig3.png'
set multiplot title 'The clean model: ⟨k_1⟩ against μ_1/μ_2 (50 seeds per point; shaded: mean ± 1 standard error of'."\n".'the mean)'
set xrange [0.8:5.2]
set xtics 1
set grid
set key off
set style fill transparent solid 0.15 noborder
set origin 0,0.20159
set size 0.33333,0.64075
set xlabel 'μ_1/μ_2'
set ylabel '⟨k_1⟩'
set title '(a) φ_1/φ_2 = 0.053'
set yrange [0:6.5]
set ytics 2
plot 'fig3.dat' index 0 using 1:3:4 with filledcurves lc rgb '#000000' notitle, \
     'fig3.dat' index 0 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#000000' pt 7 dt 1 title 'DD (disk + disk)', \
     'fig3.dat' index 1 using 1:3:4 with filledcurves lc rgb '#882255' notitle, \
     'fig3.dat' index 1 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#882255' pt 5 dt (10,5) title 'TT (triangle + triangle)', \
     'fig3.dat' index 2 using 1:3:4 with filledcurves lc rgb '#228833' notitle, \
     'fig3.dat' index 2 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#228833' pt 9 dt (2,4) title 'DT (disk + triangle)', \
     'fig3.dat' index 3 using 1:3:4 with filledcurves lc rgb '#DDAA33' notitle, \
     'fig3.dat' index 3 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) title 'TD (triangle + disk)'
set origin 0.33333,0.20159
set size 0.33333,0.64075
set xlabel 'μ_1/μ_2'
unset ylabel
set title '(b) φ_1/φ_2 = 0.333'
set yrange [0:4.5]
set ytics 1
plot 'fig3.dat' index 4 using 1:3:4 with filledcurves lc rgb '#000000' notitle, \
     'fig3.dat' index 4 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#000000' pt 7 dt 1 title 'DD (disk + disk)', \
     'fig3.dat' index 5 using 1:3:4 with filledcurves lc rgb '#882255' notitle, \
     'fig3.dat' index 5 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#882255' pt 5 dt (10,5) title 'TT (triangle + triangle)', \
     'fig3.dat' index 6 using 1:3:4 with filledcurves lc rgb '#228833' notitle, \
     'fig3.dat' index 6 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#228833' pt 9 dt (2,4) title 'DT (disk + triangle)', \
     'fig3.dat' index 7 using 1:3:4 with filledcurves lc rgb '#DDAA33' notitle, \
     'fig3.dat' index 7 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) title 'TD (triangle + disk)'
set origin 0.66667,0.20159
set size 0.33333,0.64075
set xlabel 'μ_1/μ_2'
unset ylabel
set title '(c) φ_1/φ_2 = 1'
set yrange [0:3]
set ytics 1
plot 'fig3.dat' index 8 using 1:3:4 with filledcurves lc rgb '#000000' notitle, \
     'fig3.dat' index 8 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#000000' pt 7 dt 1 title 'DD (disk + disk)', \
     'fig3.dat' index 9 using 1:3:4 with filledcurves lc rgb '#882255' notitle, \
     'fig3.dat' index 9 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#882255' pt 5 dt (10,5) title 'TT (triangle + triangle)', \
     'fig3.dat' index 10 using 1:3:4 with filledcurves lc rgb '#228833' notitle, \
     'fig3.dat' index 10 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#228833' pt 9 dt (2,4) title 'DT (disk + triangle)', \
     'fig3.dat' index 11 using 1:3:4 with filledcurves lc rgb '#DDAA33' notitle, \
     'fig3.dat' index 11 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) title 'TD (triangle + disk)'
set origin 0,0
set size 1,0.20159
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
set key title 'type 1 + type 2'
plot NaN with linespoints lw 1.5 ps 0.55 lc rgb '#000000' pt 7 dt 1 title 'DD (disk + disk)', \
     NaN with linespoints lw 1.5 ps 0.55 lc rgb '#882255' pt 5 dt (10,5) title 'TT (triangle + triangle)', \
     NaN with linespoints lw 1.5 ps 0.55 lc rgb '#228833' pt 9 dt (2,4) title 'DT (disk + triangle)', \
     NaN with linespoints lw 1.5 ps 0.55 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) title 'TD (triangle + disk)'
unset multiplot
