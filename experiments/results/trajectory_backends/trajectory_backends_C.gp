set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'trajectory_backends_C.png'
set title 'coverage C'
set xlabel 'time [min]'
set ylabel 'coverage C [%]'
set yrange [0:100]
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'trajectory_backends_C.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'trajectory_backends_C.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title 'SC-Explorer ramp / on arrival (paper)' noenhanced, 'trajectory_backends_C.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'trajectory_backends_C.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title 'SC-Explorer ceres / on arrival' noenhanced, 'trajectory_backends_C.dat' index 2 using 1:($2-$3):($2+$3) with filledcurves lc 3 notitle, 'trajectory_backends_C.dat' index 2 using 1:2 with lines lw 2 dt 1 lc 3 title 'SC-Explorer ceres / ahead' noenhanced, 'trajectory_backends_C.dat' index 3 using 1:($2-$3):($2+$3) with filledcurves lc 4 notitle, 'trajectory_backends_C.dat' index 3 using 1:2 with lines lw 2 dt 1 lc 4 title 'Active3D + TSDF ramp / on arrival (paper)' noenhanced, 'trajectory_backends_C.dat' index 4 using 1:($2-$3):($2+$3) with filledcurves lc 5 notitle, 'trajectory_backends_C.dat' index 4 using 1:2 with lines lw 2 dt 1 lc 5 title 'Active3D + TSDF ceres / on arrival' noenhanced, 'trajectory_backends_C.dat' index 5 using 1:($2-$3):($2+$3) with filledcurves lc 6 notitle, 'trajectory_backends_C.dat' index 5 using 1:2 with lines lw 2 dt 1 lc 6 title 'Active3D + TSDF ceres / ahead' noenhanced
set terminal pdfcairo size 6in,4in enhanced font 'sans,9'
set output 'trajectory_backends_C.pdf'
replot
set output
