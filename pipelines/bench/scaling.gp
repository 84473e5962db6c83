# Cost per particle-step against particle count (make bench): in, out
set terminal pngcairo size 800,500
set output out
set datafile separator ','
stats in using 4 every ::1 nooutput
m = STATS_median
set logscale x
set xlabel 'particles (3D dam break)'
set ylabel 'ns per particle-step (1 thread)'
set yrange [0:*]
set grid
set key bottom right
set title sprintf('cost per particle-step; dashed: median %.0f ns +/- 20 %%', m)
plot in using 2:4 every ::1 with linespoints lw 2 pt 7 title 'sphcoast', \
     1.2 * m with lines dt 2 lc rgb 'gray' notitle, 0.8 * m with lines dt 2 lc rgb 'gray' notitle
