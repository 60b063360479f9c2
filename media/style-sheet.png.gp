# magrains plot --style-sheet: every mark of the plots (regenerate with `gnuplot <this file>`)
set terminal pngcairo size 2067,873 enhanced font 'DejaVu Sans,9' fontscale 3.125 linewidth 3.125 pointscale 3.125
set output 'style-sheet.png'
set title 'Mixtures: colour, filled marker, dash (left). A second variable: levels (right)'
unset xtics
unset ytics
unset border
unset key
set xrange [-0.3:9.6]
set yrange [0.4:6.6]
set label 1 'DD (disk + disk)   #000000' at 1.8,6 left
set label 2 'TT (triangle + triangle)   #882255' at 1.8,5 left
set label 3 'DT (disk + triangle)   #228833' at 1.8,4 left
set label 4 'TD (triangle + disk)   #DDAA33' at 1.8,3 left
set label 5 'level 1 of 6   #262626' at 7,6 left
set label 6 'level 2 of 6   #3E3E3E' at 7,5 left
set label 7 'level 3 of 6   #575757' at 7,4 left
set label 8 'level 4 of 6   #727272' at 7,3 left
set label 9 'level 5 of 6   #8E8E8E' at 7,2 left
set label 10 'level 6 of 6   #ABABAB' at 7,1 left
plot 'style-sheet.dat' index 0 using 1:2 with linespoints lw 1.5 ps 0.7 lc rgb '#000000' pt 7 dt 1 notitle, \
     'style-sheet.dat' index 1 using 1:2 with linespoints lw 1.5 ps 0.7 lc rgb '#882255' pt 5 dt (10,5) notitle, \
     'style-sheet.dat' index 2 using 1:2 with linespoints lw 1.5 ps 0.7 lc rgb '#228833' pt 9 dt (2,4) notitle, \
     'style-sheet.dat' index 3 using 1:2 with linespoints lw 1.5 ps 0.7 lc rgb '#DDAA33' pt 13 dt (10,4,2,4) notitle, \
     'style-sheet.dat' index 4 using 1:2 with linespoints lw 1.5 ps 0.7 lc rgb '#262626' pt 6 dt 1 notitle, \
     'style-sheet.dat' index 5 using 1:2 with linespoints lw 1.5 ps 0.7 lc rgb '#3E3E3E' pt 4 dt (10,5) notitle, \
     'style-sheet.dat' index 6 using 1:2 with linespoints lw 1.5 ps 0.7 lc rgb '#575757' pt 8 dt (2,4) notitle, \
     'style-sheet.dat' index 7 using 1:2 with linespoints lw 1.5 ps 0.7 lc rgb '#727272' pt 12 dt (10,4,2,4) notitle, \
     'style-sheet.dat' index 8 using 1:2 with linespoints lw 1.5 ps 0.7 lc rgb '#8E8E8E' pt 10 dt (18,6) notitle, \
     'style-sheet.dat' index 9 using 1:2 with linespoints lw 1.5 ps 0.7 lc rgb '#ABABAB' pt 14 dt (6,3,2,3,2,3) notitle
