set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'out/replan_horizon_report/horizon_C.png'
set title 'coverage C'
set xlabel 'time [min]'
set ylabel 'coverage C [%]'
set yrange [0:100]
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'out/replan_horizon_report/horizon_C.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'out/replan_horizon_report/horizon_C.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title '1 segment / 1 s' noenhanced, 'out/replan_horizon_report/horizon_C.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'out/replan_horizon_report/horizon_C.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title '1 segment / 2 s' noenhanced, 'out/replan_horizon_report/horizon_C.dat' index 2 using 1:($2-$3):($2+$3) with filledcurves lc 3 notitle, 'out/replan_horizon_report/horizon_C.dat' index 2 using 1:2 with lines lw 2 dt 1 lc 3 title '3 segments / 1 s' noenhanced, 'out/replan_horizon_report/horizon_C.dat' index 3 using 1:($2-$3):($2+$3) with filledcurves lc 4 notitle, 'out/replan_horizon_report/horizon_C.dat' index 3 using 1:2 with lines lw 2 dt 1 lc 4 title '3 segments / 2 s' noenhanced, 'out/replan_horizon_report/horizon_C.dat' index 4 using 1:($2-$3):($2+$3) with filledcurves lc 5 notitle, 'out/replan_horizon_report/horizon_C.dat' index 4 using 1:2 with lines lw 2 dt 1 lc 5 title '3 segments / 3 s' noenhanced
