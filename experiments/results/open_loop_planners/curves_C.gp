set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output '/work/out/open_loop_report/curves_C.png'
set title 'coverage C'
set xlabel 'time [min]'
set ylabel 'coverage C [%]'
set yrange [0:100]
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot '/work/out/open_loop_report/curves_C.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, '/work/out/open_loop_report/curves_C.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title 'sc_explorer/record' noenhanced, '/work/out/open_loop_report/curves_C.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, '/work/out/open_loop_report/curves_C.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title 'sc_explorer/base' noenhanced
