# magrains plot: Figure 3 (regenerate the figure with `gnuplot <this file>`)
set terminal pngcairo size 1620,560 enhanced font 'DejaVu Sans,12'
set output 'fig3-authors.png'
set multiplot layout 1,3 title 'The authors'' model, P = 10: ⟨k_1⟩ against μ_1/μ_2 (20 seeds per point; shaded: mean ± 1 standard error of the mean)'
set xlabel 'μ_1/μ_2'
set ylabel '⟨k_1⟩'
set xrange [0.8:5.2]
set xtics 1
set grid
set key top left font ',10' spacing 1.1 title 'type 1 + type 2' left opaque
set style fill transparent solid 0.15 noborder
set title '(a) φ_1/φ_2 = 0.053'
set key on
set yrange [0:7.5]
plot 'fig3-authors.dat' index 0 using 1:3:4 with filledcurves lc rgb '#000000' notitle, \
     'fig3-authors.dat' index 0 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#000000' pt 7 dt 1 title 'DD (disk + disk)', \
     'fig3-authors.dat' index 1 using 1:3:4 with filledcurves lc rgb '#882255' notitle, \
     'fig3-authors.dat' index 1 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#882255' pt 5 dt (10,5) title 'TT (triangle + triangle)', \
     'fig3-authors.dat' index 2 using 1:3:4 with filledcurves lc rgb '#228833' notitle, \
     'fig3-authors.dat' index 2 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#228833' pt 9 dt (2,4) title 'DT (disk + triangle)', \
     'fig3-authors.dat' index 3 using 1:3:4 with filledcurves lc rgb '#DDAA33' notitle, \
     'fig3-authors.dat' index 3 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) title 'TD (triangle + disk)'
set title '(b) φ_1/φ_2 = 0.333'
set key off
set yrange [0:4]
plot 'fig3-authors.dat' index 4 using 1:3:4 with filledcurves lc rgb '#000000' notitle, \
     'fig3-authors.dat' index 4 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#000000' pt 7 dt 1 title 'DD (disk + disk)', \
     'fig3-authors.dat' index 5 using 1:3:4 with filledcurves lc rgb '#882255' notitle, \
     'fig3-authors.dat' index 5 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#882255' pt 5 dt (10,5) title 'TT (triangle + triangle)', \
     'fig3-authors.dat' index 6 using 1:3:4 with filledcurves lc rgb '#228833' notitle, \
     'fig3-authors.dat' index 6 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#228833' pt 9 dt (2,4) title 'DT (disk + triangle)', \
     'fig3-authors.dat' index 7 using 1:3:4 with filledcurves lc rgb '#DDAA33' notitle, \
     'fig3-authors.dat' index 7 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) title 'TD (triangle + disk)'
set title '(c) φ_1/φ_2 = 1.00'
set key off
set yrange [0:2.5]
plot 'fig3-authors.dat' index 8 using 1:3:4 with filledcurves lc rgb '#000000' notitle, \
     'fig3-authors.dat' index 8 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#000000' pt 7 dt 1 title 'DD (disk + disk)', \
     'fig3-authors.dat' index 9 using 1:3:4 with filledcurves lc rgb '#882255' notitle, \
     'fig3-authors.dat' index 9 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#882255' pt 5 dt (10,5) title 'TT (triangle + triangle)', \
     'fig3-authors.dat' index 10 using 1:3:4 with filledcurves lc rgb '#228833' notitle, \
     'fig3-authors.dat' index 10 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#228833' pt 9 dt (2,4) title 'DT (disk + triangle)', \
     'fig3-authors.dat' index 11 using 1:3:4 with filledcurves lc rgb '#DDAA33' notitle, \
     'fig3-authors.dat' index 11 using 1:2 with linespoints lw 2 ps 1.1 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) title 'TD (triangle + disk)'
unset multiplot
