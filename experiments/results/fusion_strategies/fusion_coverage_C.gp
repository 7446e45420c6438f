set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'fusion_coverage_C.png'
set title 'coverage C (voxels not observed) (15 runs each)'
set xlabel 'time [min]'
set ylabel 'coverage C [%]'
set yrange [0:100]
set y2label 'exploration E [%] (dotted)'
set y2range [0:100]
set ytics nomirror
set y2tics
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'fusion_coverage_C.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'fusion_coverage_C.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title 'Occupancy (Ours)' noenhanced, 'fusion_coverage_C.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'fusion_coverage_C.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title 'Probabilistic' noenhanced, 'fusion_coverage_C.dat' index 2 using 1:($2-$3):($2+$3) with filledcurves lc 3 notitle, 'fusion_coverage_C.dat' index 2 using 1:2 with lines lw 2 dt 1 lc 3 title 'Counting' noenhanced, 'fusion_coverage_C.dat' index 3 using 1:($2-$3):($2+$3) with filledcurves lc 4 notitle, 'fusion_coverage_C.dat' index 3 using 1:2 with lines lw 2 dt 1 lc 4 title 'SCFusion' noenhanced, 'fusion_coverage_C.dat' index 4 using 1:($2-$3):($2+$3) with filledcurves lc 5 notitle, 'fusion_coverage_C.dat' index 4 using 1:2 with lines lw 2 dt 1 lc 5 title 'No Fusion' noenhanced, 'fusion_coverage_C.dat' index 5 using 1:2 with lines lw 2 dt 3 lc 1 axes x1y2 title 'Occupancy (Ours) E' noenhanced, 'fusion_coverage_C.dat' index 6 using 1:2 with lines lw 2 dt 3 lc 2 axes x1y2 title 'Probabilistic E' noenhanced, 'fusion_coverage_C.dat' index 7 using 1:2 with lines lw 2 dt 3 lc 3 axes x1y2 title 'Counting E' noenhanced, 'fusion_coverage_C.dat' index 8 using 1:2 with lines lw 2 dt 3 lc 4 axes x1y2 title 'SCFusion E' noenhanced, 'fusion_coverage_C.dat' index 9 using 1:2 with lines lw 2 dt 3 lc 5 axes x1y2 title 'No Fusion E' noenhanced
set terminal pdfcairo size 6in,4in enhanced font 'sans,9'
set output 'fusion_coverage_C.pdf'
replot
set output
