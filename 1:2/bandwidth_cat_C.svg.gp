set terminal svg size 900,700 enhanced font 'Sans,10'
set output "1:2/bandwidth_cat_C.svg"
set title "Bandwidth criterion across delay (Category C)"
set xlabel 'omega_{BW} (rad/s)'
set ylabel 'tau_p (s)'
set grid
set key outside right
set xrange [0:12]
set yrange [0:*]
set label 1 'Level 1' at 9,0.02
set label 2 'Level 2' at 4,0.1
set label 3 'Level 3' at 1,0.25
plot "1:2/bandwidth_cat_C_levels.dat" index 0 using 1:2 with lines lw 3 lc rgb 'black' title 'Level 1/2', "1:2/bandwidth_cat_C_levels.dat" index 1 using 1:2 with lines lw 3 dt 2 lc rgb 'black' title 'Level 2/3', "1:2/bandwidth_cat_C.dat" index 0 using 1:2 with linespoints lw 2 pt 7 title "f8-landing-normal", "1:2/bandwidth_cat_C.dat" index 1 using 1:2 with linespoints lw 2 pt 7 title "f8-landing-spot", "1:2/bandwidth_cat_C.dat" index 2 using 1:2 with linespoints lw 2 pt 7 title "f8-landing-offset-spot", "1:2/bandwidth_cat_C.dat" index 3 using 1:2 with linespoints lw 2 pt 7 title "vra-75-landing", "1:2/bandwidth_cat_C.dat" index 4 using 1:2 with linespoints lw 2 pt 7 title "vra-86-landing", "1:2/bandwidth_cat_C.dat" index 5 using 1:2 with linespoints lw 2 pt 7 title "vra-105-landing"
