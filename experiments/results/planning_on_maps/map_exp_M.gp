set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'map_exp_M.png'
set title 'measured volume M (15 runs each)'
set xlabel 'time [min]'
set ylabel 'measured volume M [%]'
set yrange [0:100]
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'map_exp_M.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'map_exp_M.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title 'Optimistic (Ours)' noenhanced, 'map_exp_M.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'map_exp_M.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title 'Confidence (Ours)' noenhanced, 'map_exp_M.dat' index 2 using 1:($2-$3):($2+$3) with filledcurves lc 3 notitle, 'map_exp_M.dat' index 2 using 1:2 with lines lw 2 dt 1 lc 3 title 'SC-Blocking (Ours)' noenhanced, 'map_exp_M.dat' index 3 using 1:($2-$3):($2+$3) with filledcurves lc 4 notitle, 'map_exp_M.dat' index 3 using 1:2 with lines lw 2 dt 1 lc 4 title 'SC Layer' noenhanced, 'map_exp_M.dat' index 4 using 1:($2-$3):($2+$3) with filledcurves lc 5 notitle, 'map_exp_M.dat' index 4 using 1:2 with lines lw 2 dt 1 lc 5 title 'SCFusion' noenhanced, 'map_exp_M.dat' index 5 using 1:($2-$3):($2+$3) with filledcurves lc 6 notitle, 'map_exp_M.dat' index 5 using 1:2 with lines lw 2 dt 1 lc 6 title 'Exploration' noenhanced
set terminal pdfcairo size 6in,4in enhanced font 'sans,9'
set output 'map_exp_M.pdf'
replot
set output
