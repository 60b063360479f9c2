# magrains plot: Figure 3 (regenerate the PNG with `gnuplot <this file>`)
set terminal pngcairo size 1100,560 enhanced font 'DejaVu Sans,12'
set output 'fig3-calib-period.png'
set multiplot layout 1,2 title '⟨k_1⟩ against μ_1/μ_2 (10 seeds per point; shaded: mean ± 1 standard error)'
set xlabel 'μ_1/μ_2'
set ylabel '⟨k_1⟩'
set xrange [0.8:5.2]
set xtics 1
set yrange [0:6.5]
set grid
set key top left font ',10'
set style fill transparent solid 0.18 noborder
set title '(a) φ_1/φ_2 = 0.053'
plot 'fig3-calib-period.dat' index 0 using 1:3:4 with filledcurves lc rgb '#1f77b4' notitle, \
     '' index 0 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#1f77b4' title 'DD (period\_steps 1)', \
     'fig3-calib-period.dat' index 1 using 1:3:4 with filledcurves lc rgb '#d62728' notitle, \
     '' index 1 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#d62728' title 'DD (period\_steps 5)', \
     'fig3-calib-period.dat' index 2 using 1:3:4 with filledcurves lc rgb '#2ca02c' notitle, \
     '' index 2 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#2ca02c' title 'DD (period\_steps 10)', \
     'fig3-calib-period.dat' index 3 using 1:3:4 with filledcurves lc rgb '#9467bd' notitle, \
     '' index 3 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#9467bd' title 'DD (period\_steps 20)'
set title '(b) φ_1/φ_2 = 1.00'
plot 'fig3-calib-period.dat' index 4 using 1:3:4 with filledcurves lc rgb '#1f77b4' notitle, \
     '' index 4 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#1f77b4' title 'DD (period\_steps 1)', \
     'fig3-calib-period.dat' index 5 using 1:3:4 with filledcurves lc rgb '#d62728' notitle, \
     '' index 5 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#d62728' title 'DD (period\_steps 5)', \
     'fig3-calib-period.dat' index 6 using 1:3:4 with filledcurves lc rgb '#2ca02c' notitle, \
     '' index 6 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#2ca02c' title 'DD (period\_steps 10)', \
     'fig3-calib-period.dat' index 7 using 1:3:4 with filledcurves lc rgb '#9467bd' notitle, \
     '' index 7 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#9467bd' title 'DD (period\_steps 20)'
unset multiplot
