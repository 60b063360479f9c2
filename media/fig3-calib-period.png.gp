# magrains plot: Figure 3 (regenerate the figure with `gnuplot <this file>`)
set terminal pngcairo size 2067,1157 enhanced font 'DejaVu Sans,9' fontscale 3.125 linewidth 3.125 pointscale 3.125
set output 'fig3-calib-period.png'
set multiplot title '⟨k_1⟩ against μ_1/μ_2 (10 seeds per point; shaded: mean ± 1 standard error of the mean)'
set xrange [0.8:5.2]
set xtics 1
set grid
set key off
set style fill transparent solid 0.15 noborder
set origin 0,0.15922
set size 0.5,0.75912
set xlabel 'μ_1/μ_2'
set ylabel '⟨k_1⟩'
set title '(a) φ_1/φ_2 = 0.053'
set yrange [0:6.5]
set ytics 2
plot 'fig3-calib-period.dat' index 0 using 1:3:4 with filledcurves lc rgb '#262626' notitle, \
     'fig3-calib-period.dat' index 0 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#262626' pt 6 dt 1 title 'P = 1 step', \
     'fig3-calib-period.dat' index 1 using 1:3:4 with filledcurves lc rgb '#4E4E4E' notitle, \
     'fig3-calib-period.dat' index 1 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#4E4E4E' pt 4 dt (10,5) title 'P = 5 steps', \
     'fig3-calib-period.dat' index 2 using 1:3:4 with filledcurves lc rgb '#7B7B7B' notitle, \
     'fig3-calib-period.dat' index 2 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#7B7B7B' pt 8 dt (2,4) title 'P = 10 steps', \
     'fig3-calib-period.dat' index 3 using 1:3:4 with filledcurves lc rgb '#ABABAB' notitle, \
     'fig3-calib-period.dat' index 3 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#ABABAB' pt 12 dt (10,4,2,4) title 'P = 20 steps'
set origin 0.5,0.15922
set size 0.5,0.75912
set xlabel 'μ_1/μ_2'
unset ylabel
set title '(b) φ_1/φ_2 = 1'
set yrange [0:2.5]
set ytics 0.5
plot 'fig3-calib-period.dat' index 4 using 1:3:4 with filledcurves lc rgb '#262626' notitle, \
     'fig3-calib-period.dat' index 4 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#262626' pt 6 dt 1 title 'P = 1 step', \
     'fig3-calib-period.dat' index 5 using 1:3:4 with filledcurves lc rgb '#4E4E4E' notitle, \
     'fig3-calib-period.dat' index 5 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#4E4E4E' pt 4 dt (10,5) title 'P = 5 steps', \
     'fig3-calib-period.dat' index 6 using 1:3:4 with filledcurves lc rgb '#7B7B7B' notitle, \
     'fig3-calib-period.dat' index 6 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#7B7B7B' pt 8 dt (2,4) title 'P = 10 steps', \
     'fig3-calib-period.dat' index 7 using 1:3:4 with filledcurves lc rgb '#ABABAB' notitle, \
     'fig3-calib-period.dat' index 7 using 1:2 with linespoints lw 1.5 ps 0.55 lc rgb '#ABABAB' pt 12 dt (10,4,2,4) title 'P = 20 steps'
set origin 0,0
set size 1,0.15922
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
set key title 'DD (disk + disk)'
plot NaN with linespoints lw 1.5 ps 0.55 lc rgb '#262626' pt 6 dt 1 title 'P = 1 step', \
     NaN with linespoints lw 1.5 ps 0.55 lc rgb '#4E4E4E' pt 4 dt (10,5) title 'P = 5 steps', \
     NaN with linespoints lw 1.5 ps 0.55 lc rgb '#7B7B7B' pt 8 dt (2,4) title 'P = 10 steps', \
     NaN with linespoints lw 1.5 ps 0.55 lc rgb '#ABABAB' pt 12 dt (10,4,2,4) title 'P = 20 steps'
unset multiplot
