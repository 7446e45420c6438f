set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'placement_C.png'
set title 'coverage C'
set xlabel 'time [min]'
set ylabel 'coverage C [%]'
set yrange [0:100]
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'placement_C.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'placement_C.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title 'sc_explorer/oracleahead34' noenhanced, 'placement_C.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'placement_C.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title 'sc_explorer/oraclepointsmin' noenhanced
set terminal pdfcairo size 6in,4in enhanced font 'sans,9'
set output 'placement_C.pdf'
replot
set output
