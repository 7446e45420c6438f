set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'full_paper_scale_M.png'
set title 'measured volume M (15 runs each)'
set xlabel 'time [min]'
set ylabel 'measured volume M [%]'
set yrange [0:100]
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'full_paper_scale_M.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'full_paper_scale_M.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title 'SC-Explorer (Ours)' noenhanced, 'full_paper_scale_M.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'full_paper_scale_M.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title 'Active3D + TSDF' noenhanced, 'full_paper_scale_M.dat' index 2 using 1:($2-$3):($2+$3) with filledcurves lc 3 notitle, 'full_paper_scale_M.dat' index 2 using 1:2 with lines lw 2 dt 1 lc 3 title 'Active3D + SCFusion' noenhanced, 'full_paper_scale_M.dat' index 3 using 1:($2-$3):($2+$3) with filledcurves lc 4 notitle, 'full_paper_scale_M.dat' index 3 using 1:2 with lines lw 2 dt 1 lc 4 title 'Oracle' noenhanced
set terminal pdfcairo size 6in,4in enhanced font 'sans,9'
set output 'full_paper_scale_M.pdf'
replot
set output
