set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'placement_M.png'
set title 'measured volume M'
set xlabel 'time [min]'
set ylabel 'measured volume M [%]'
set yrange [0:100]
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'placement_M.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'placement_M.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title 'sc_explorer/oracleahead34' noenhanced, 'placement_M.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'placement_M.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title 'sc_explorer/oraclepointsmin' noenhanced
set terminal pdfcairo size 6in,4in enhanced font 'sans,9'
set output 'placement_M.pdf'
replot
set output
