set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'confidence_coverage_t300s.png'
set title 'metrics at t = 5 min (voxels not observed) (15 runs each)'
set xlabel 'tau_c'
set ylabel '[%]'
set yrange [0:100]
set offsets graph 0.05, graph 0.05, 0, 0
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'confidence_coverage_t300s.dat' index 0 using 1:2:(valid(3) ? $3 : 0) with yerrorbars pt 7 lc 1 title 'E' noenhanced, 'confidence_coverage_t300s.dat' index 0 using 1:2 with lines dt 1 lc 1 notitle, 'confidence_coverage_t300s.dat' index 1 using 1:2:(valid(3) ? $3 : 0) with yerrorbars pt 7 lc 2 title 'C' noenhanced, 'confidence_coverage_t300s.dat' index 1 using 1:2 with lines dt 1 lc 2 notitle
set terminal pdfcairo size 6in,4in enhanced font 'sans,9'
set output 'confidence_coverage_t300s.pdf'
replot
set output
