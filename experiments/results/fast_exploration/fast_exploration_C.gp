set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'fast_exploration_C.png'
set title 'coverage C (30 runs each)'
set xlabel 'time [min]'
set ylabel 'coverage C [%]'
set yrange [0:100]
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'fast_exploration_C.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'fast_exploration_C.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title 'Frontier + TSDF' noenhanced, 'fast_exploration_C.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'fast_exploration_C.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title 'Frontier + SC map' noenhanced, 'fast_exploration_C.dat' index 2 using 1:($2-$3):($2+$3) with filledcurves lc 3 notitle, 'fast_exploration_C.dat' index 2 using 1:2 with lines lw 2 dt 1 lc 3 title 'Active3D + TSDF' noenhanced, 'fast_exploration_C.dat' index 3 using 1:($2-$3):($2+$3) with filledcurves lc 4 notitle, 'fast_exploration_C.dat' index 3 using 1:2 with lines lw 2 dt 1 lc 4 title 'Active3D + TSDF continuous' noenhanced, 'fast_exploration_C.dat' index 4 using 1:($2-$3):($2+$3) with filledcurves lc 5 notitle, 'fast_exploration_C.dat' index 4 using 1:2 with lines lw 2 dt 1 lc 5 title 'SC-Explorer' noenhanced, 'fast_exploration_C.dat' index 5 using 1:($2-$3):($2+$3) with filledcurves lc 6 notitle, 'fast_exploration_C.dat' index 5 using 1:2 with lines lw 2 dt 1 lc 6 title 'SC-Explorer continuous' noenhanced
set terminal pdfcairo size 6in,4in enhanced font 'sans,9'
set output 'fast_exploration_C.pdf'
replot
set output
