set terminal svg size 900,700 enhanced font 'Sans,10'
set output "1,/bandwidth_chart.svg"
set title "utility-uav (Category A)"
set xlabel 'omega_{BW} (rad/s)'
set ylabel 'tau_p (s)'
set grid
set key outside right
set xrange [0:12]
set yrange [0:*]
set label 1 'Level 1' at 9,0.02
set label 2 'Level 2' at 4,0.1
set label 3 'Level 3' at 1,0.25
plot "1,/bandwidth_chart_levels.dat" index 0 using 1:2 with lines lw 3 lc rgb 'black' title 'Level 1/2', "1,/bandwidth_chart_levels.dat" index 1 using 1:2 with lines lw 3 dt 2 lc rgb 'black' title 'Level 2/3', "1,/bandwidth_chart.dat" index 0 using 1:2 with linespoints lw 2 pt 7 title "utility-uav"
