set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'experiments/results/frontier_baseline/frontier_M.png'
set title 'measured volume M'
set xlabel 'time [min]'
set ylabel 'measured volume M [%]'
set yrange [0:100]
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'experiments/results/frontier_baseline/frontier_M.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'experiments/results/frontier_baseline/frontier_M.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title 'Frontier + TSDF' noenhanced, 'experiments/results/frontier_baseline/frontier_M.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'experiments/results/frontier_baseline/frontier_M.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title 'Frontier + SC map' noenhanced, 'experiments/results/frontier_baseline/frontier_M.dat' index 2 using 1:($2-$3):($2+$3) with filledcurves lc 3 notitle, 'experiments/results/frontier_baseline/frontier_M.dat' index 2 using 1:2 with lines lw 2 dt 1 lc 3 title 'SC-Explorer' noenhanced, 'experiments/results/frontier_baseline/frontier_M.dat' index 3 using 1:($2-$3):($2+$3) with filledcurves lc 4 notitle, 'experiments/results/frontier_baseline/frontier_M.dat' index 3 using 1:2 with lines lw 2 dt 1 lc 4 title 'Active3D + TSDF' noenhanced
