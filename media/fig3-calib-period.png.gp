# magrains plot: Figure 3 (regenerate the figure with `gnuplot <this file>`)
set terminal pngcairo size 1100,560 enhanced font 'DejaVu Sans,12'
set output 'fig3-calib-period.png'
set multiplot layout 1,2 title '⟨k_1⟩ against μ_1/μ_2 (10 seeds per point; shaded: mean ± 1 standard error)'
set xlabel 'μ_1/μ_2'
set ylabel '⟨k_1⟩'
set xrange [0.8:5.2]
set xtics 1
set yrange [0:8.5]
set grid
set key top left font ',10' spacing 1.1 title 'DD (disk + disk)' left opaque
set style fill transparent solid 0.15 noborder
set title '(a) φ_1/φ_2 = 0.053'
set key on
plot 'fig3-calib-period.dat' index 0 using 1:3:4 with filledcurves lc rgb '#000000' notitle, \
     'fig3-calib-period.dat' index 0 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#000000' pt 7 dt 1 title 'P = 1 steps', \
     'fig3-calib-period.dat' index 1 using 1:3:4 with filledcurves lc rgb '#004488' notitle, \
     'fig3-calib-period.dat' index 1 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#004488' pt 5 dt (10,5) title 'P = 5 steps', \
     'fig3-calib-period.dat' index 2 using 1:3:4 with filledcurves lc rgb '#BB5566' notitle, \
     'fig3-calib-period.dat' index 2 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#BB5566' pt 9 dt (2,4) title 'P = 10 steps', \
     'fig3-calib-period.dat' index 3 using 1:3:4 with filledcurves lc rgb '#DDAA33' notitle, \
     'fig3-calib-period.dat' index 3 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) title 'P = 20 steps'
set title '(b) φ_1/φ_2 = 1.00'
set key off
plot 'fig3-calib-period.dat' index 4 using 1:3:4 with filledcurves lc rgb '#000000' notitle, \
     'fig3-calib-period.dat' index 4 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#000000' pt 7 dt 1 title 'P = 1 steps', \
     'fig3-calib-period.dat' index 5 using 1:3:4 with filledcurves lc rgb '#004488' notitle, \
     'fig3-calib-period.dat' index 5 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#004488' pt 5 dt (10,5) title 'P = 5 steps', \
     'fig3-calib-period.dat' index 6 using 1:3:4 with filledcurves lc rgb '#BB5566' notitle, \
     'fig3-calib-period.dat' index 6 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#BB5566' pt 9 dt (2,4) title 'P = 10 steps', \
     'fig3-calib-period.dat' index 7 using 1:3:4 with filledcurves lc rgb '#DDAA33' notitle, \
     'fig3-calib-period.dat' index 7 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) title 'P = 20 steps'
unset multiplot
