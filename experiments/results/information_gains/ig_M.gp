set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'ig_M.png'
set title 'measured volume M (15 runs each)'
set xlabel 'time [min]'
set ylabel 'measured volume M [%]'
set yrange [0:100]
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'ig_M.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'ig_M.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title 'sc_explorer/sc-network' noenhanced, 'ig_M.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'ig_M.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title 'sc_explorer/hybrid-network' noenhanced, 'ig_M.dat' index 2 using 1:($2-$3):($2+$3) with filledcurves lc 3 notitle, 'ig_M.dat' index 2 using 1:2 with lines lw 2 dt 1 lc 3 title 'sc_explorer/occ-network' noenhanced, 'ig_M.dat' index 3 using 1:($2-$3):($2+$3) with filledcurves lc 4 notitle, 'ig_M.dat' index 3 using 1:2 with lines lw 2 dt 1 lc 4 title 'sc_explorer/conf-network' noenhanced, 'ig_M.dat' index 4 using 1:($2-$3):($2+$3) with filledcurves lc 5 notitle, 'ig_M.dat' index 4 using 1:2 with lines lw 2 dt 1 lc 5 title 'sc_explorer/exp-network' noenhanced, 'ig_M.dat' index 5 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'ig_M.dat' index 5 using 1:2 with lines lw 2 dt 2 lc 1 title 'sc_explorer/sc-oracle' noenhanced, 'ig_M.dat' index 6 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'ig_M.dat' index 6 using 1:2 with lines lw 2 dt 2 lc 2 title 'sc_explorer/hybrid-oracle' noenhanced, 'ig_M.dat' index 7 using 1:($2-$3):($2+$3) with filledcurves lc 3 notitle, 'ig_M.dat' index 7 using 1:2 with lines lw 2 dt 2 lc 3 title 'sc_explorer/occ-oracle' noenhanced, 'ig_M.dat' index 8 using 1:($2-$3):($2+$3) with filledcurves lc 4 notitle, 'ig_M.dat' index 8 using 1:2 with lines lw 2 dt 2 lc 4 title 'sc_explorer/conf-oracle' noenhanced, 'ig_M.dat' index 9 using 1:($2-$3):($2+$3) with filledcurves lc 5 notitle, 'ig_M.dat' index 9 using 1:2 with lines lw 2 dt 2 lc 5 title 'sc_explorer/exp-oracle' noenhanced
set terminal pdfcairo size 6in,4in enhanced font 'sans,9'
set output 'ig_M.pdf'
replot
set output
