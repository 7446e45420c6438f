set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'fusion_quality_P.png'
set title 'precision P (voxels not observed) (15 runs each)'
set xlabel 'time [min]'
set ylabel 'precision P [%]'
set yrange [0:100]
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'fusion_quality_P.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'fusion_quality_P.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title 'Occupancy (Ours)' noenhanced, 'fusion_quality_P.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'fusion_quality_P.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title 'Probabilistic' noenhanced, 'fusion_quality_P.dat' index 2 using 1:($2-$3):($2+$3) with filledcurves lc 3 notitle, 'fusion_quality_P.dat' index 2 using 1:2 with lines lw 2 dt 1 lc 3 title 'Counting' noenhanced, 'fusion_quality_P.dat' index 3 using 1:($2-$3):($2+$3) with filledcurves lc 4 notitle, 'fusion_quality_P.dat' index 3 using 1:2 with lines lw 2 dt 1 lc 4 title 'SCFusion' noenhanced, 'fusion_quality_P.dat' index 4 using 1:($2-$3):($2+$3) with filledcurves lc 5 notitle, 'fusion_quality_P.dat' index 4 using 1:2 with lines lw 2 dt 1 lc 5 title 'No Fusion' noenhanced
set terminal pdfcairo size 6in,4in enhanced font 'sans,9'
set output 'fusion_quality_P.pdf'
replot
set output
