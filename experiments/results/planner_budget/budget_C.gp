set terminal pngcairo size 900,600 enhanced font 'sans,11'
set output 'budget_C.png'
set title 'coverage C (15 runs each)'
set xlabel 'time [min]'
set ylabel 'coverage C [%]'
set yrange [0:100]
set grid
set key bottom right
set style fill transparent solid 0.2 noborder
plot 'budget_C.dat' index 0 using 1:($2-$3):($2+$3) with filledcurves lc 1 notitle, 'budget_C.dat' index 0 using 1:2 with lines lw 2 dt 1 lc 1 title '12 attempts/s' noenhanced, 'budget_C.dat' index 1 using 1:($2-$3):($2+$3) with filledcurves lc 2 notitle, 'budget_C.dat' index 1 using 1:2 with lines lw 2 dt 1 lc 2 title '25 attempts/s' noenhanced, 'budget_C.dat' index 2 using 1:($2-$3):($2+$3) with filledcurves lc 3 notitle, 'budget_C.dat' index 2 using 1:2 with lines lw 2 dt 1 lc 3 title '50 attempts/s' noenhanced, 'budget_C.dat' index 3 using 1:($2-$3):($2+$3) with filledcurves lc 4 notitle, 'budget_C.dat' index 3 using 1:2 with lines lw 2 dt 1 lc 4 title '100 attempts/s' noenhanced, 'budget_C.dat' index 4 using 1:($2-$3):($2+$3) with filledcurves lc 5 notitle, 'budget_C.dat' index 4 using 1:2 with lines lw 2 dt 1 lc 5 title '200 attempts/s' noenhanced, 'budget_C.dat' index 5 using 1:($2-$3):($2+$3) with filledcurves lc 6 notitle, 'budget_C.dat' index 5 using 1:2 with lines lw 2 dt 1 lc 6 title '400 attempts/s' noenhanced, 'budget_C.dat' index 6 using 1:($2-$3):($2+$3) with filledcurves lc 7 notitle, 'budget_C.dat' index 6 using 1:2 with lines lw 2 dt 1 lc 7 title '800 attempts/s' noenhanced
set terminal pdfcairo size 6in,4in enhanced font 'sans,9'
set output 'budget_C.pdf'
replot
set output
