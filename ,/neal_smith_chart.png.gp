set terminal pngcairo size 900,700 enhanced font 'Sans,10'
set output ",/neal_smith_chart.png"
set title "utility-uav (Neal-Smith, 'old' boundaries)"
set xlabel 'pilot compensation (deg)'
set ylabel '|theta/theta_c|_{max} (dB)'
set grid
set key outside right
set xrange [-60:100]
set yrange [-20:30]
set label 1 'Level 1' at -5,0
set label 2 'Level 2' at 20,7
set label 3 'Level 3' at 20,16
plot ",/neal_smith_chart_levels.dat" index 0 using 1:2 with lines lw 3 lc rgb 'black' title 'Level 1/2', ",/neal_smith_chart_levels.dat" index 1 using 1:2 with lines lw 3 dt 2 lc rgb 'black' title 'Level 2/3', ",/neal_smith_chart.dat" index 0 using 1:2 with linespoints lw 2 pt 7 title "utility-uav"
