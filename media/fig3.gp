# magrains plot: Figure 3 (regenerate the PNG with `gnuplot <this file>`)
set terminal pngcairo size 1620,560 enhanced font 'DejaVu Sans,12'
set output 'fig3.png'
set multiplot layout 1,3 title '⟨k_1⟩ against μ_1/μ_2 (50 seeds per point; shaded: mean ± 1 sd over seeds)'
set xlabel 'μ_1/μ_2'
set ylabel '⟨k_1⟩'
set xrange [0.8:5.2]
set xtics 1
set yrange [0:6.5]
set grid
set key top left font ',10'
set style fill transparent solid 0.18 noborder
set title '(a) φ_1/φ_2 = 0.053'
plot 'fig3.dat' index 0 using 1:3:4 with filledcurves lc rgb '#1f77b4' notitle, \
     '' index 0 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#1f77b4' title 'DD', \
     'fig3.dat' index 1 using 1:3:4 with filledcurves lc rgb '#d62728' notitle, \
     '' index 1 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#d62728' title 'TT', \
     'fig3.dat' index 2 using 1:3:4 with filledcurves lc rgb '#2ca02c' notitle, \
     '' index 2 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#2ca02c' title 'DT', \
     'fig3.dat' index 3 using 1:3:4 with filledcurves lc rgb '#9467bd' notitle, \
     '' index 3 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#9467bd' title 'TD'
set title '(b) φ_1/φ_2 = 0.333'
plot 'fig3.dat' index 4 using 1:3:4 with filledcurves lc rgb '#1f77b4' notitle, \
     '' index 4 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#1f77b4' title 'DD', \
     'fig3.dat' index 5 using 1:3:4 with filledcurves lc rgb '#d62728' notitle, \
     '' index 5 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#d62728' title 'TT', \
     'fig3.dat' index 6 using 1:3:4 with filledcurves lc rgb '#2ca02c' notitle, \
     '' index 6 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#2ca02c' title 'DT', \
     'fig3.dat' index 7 using 1:3:4 with filledcurves lc rgb '#9467bd' notitle, \
     '' index 7 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#9467bd' title 'TD'
set title '(c) φ_1/φ_2 = 1.00'
plot 'fig3.dat' index 8 using 1:3:4 with filledcurves lc rgb '#1f77b4' notitle, \
     '' index 8 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#1f77b4' title 'DD', \
     'fig3.dat' index 9 using 1:3:4 with filledcurves lc rgb '#d62728' notitle, \
     '' index 9 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#d62728' title 'TT', \
     'fig3.dat' index 10 using 1:3:4 with filledcurves lc rgb '#2ca02c' notitle, \
     '' index 10 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#2ca02c' title 'DT', \
     'fig3.dat' index 11 using 1:3:4 with filledcurves lc rgb '#9467bd' notitle, \
     '' index 11 using 1:2 with linespoints lw 2 pt 7 ps 0.8 dt 1 lc rgb '#9467bd' title 'TD'
unset multiplot
