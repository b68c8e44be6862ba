set terminal pngcairo size 900,700 enhanced font 'Sans,10'
set output "0x10/bandwidth_cat_A.png"
set title "Bandwidth criterion across delay (Category A)"
set xlabel 'omega_{BW} (rad/s)'
set ylabel 'tau_p (s)'
set grid
set key outside right
set xrange [0:12]
set yrange [0:*]
set label 1 'Level 1' at 9,0.02
set label 2 'Level 2' at 4,0.1
set label 3 'Level 3' at 1,0.25
plot "0x10/bandwidth_cat_A_levels.dat" index 0 using 1:2 with lines lw 3 lc rgb 'black' title 'Level 1/2', "0x10/bandwidth_cat_A_levels.dat" index 1 using 1:2 with lines lw 3 dt 2 lc rgb 'black' title 'Level 2/3', "0x10/bandwidth_cat_A.dat" index 0 using 1:2 with linespoints lw 2 pt 7 title "f8-formation-sas", "0x10/bandwidth_cat_A.dat" index 1 using 1:2 with linespoints lw 2 pt 7 title "f8-formation-isas", "0x10/bandwidth_cat_A.dat" index 2 using 1:2 with linespoints lw 2 pt 7 title "f8-formation-direct", "0x10/bandwidth_cat_A.dat" index 3 using 1:2 with linespoints lw 2 pt 7 title "vra-105-tracking", "0x10/bandwidth_cat_A.dat" index 4 using 1:2 with linespoints lw 2 pt 7 title "utility-uav"
