set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'experiments/results/full_systems_large/full_large_C.png'
set title 'coverage C'
set xlabel 'time [min]'
set ylabel 'coverage C [%]'
set yrange [0:100]
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'experiments/results/full_systems_large/full_large_C.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'experiments/results/full_systems_large/full_large_C.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title 'SC-Explorer (Ours)' noenhanced, 'experiments/results/full_systems_large/full_large_C.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'experiments/results/full_systems_large/full_large_C.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title 'Active3D + TSDF' noenhanced
