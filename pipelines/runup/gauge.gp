# Water level at the cliff (0.5 dx in front of the end wall) and at the ramp toe. Set cliff, toe, out.
set terminal pngcairo size 900,500 noenhanced
set output out
set datafile separator comma
set xlabel 't (s)'; set ylabel 'eta (m)'
set key top left
set grid
plot cliff every ::1 using 1:2 with lines lw 2 title 'cliff gauge (eta, y of the surface)', \
     toe every ::1 using 1:2 with lines lw 1 title 'ramp-toe gauge', \
     0.21 with lines dt 2 lc rgb 'gray' title 'plain / still water level 0.21 m'
