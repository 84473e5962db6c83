# Fig. 1-style snapshot: particles coloured by speed (CSV from `sphpost csv`). Set in, out, ttl.
set terminal pngcairo size 1400,420 noenhanced
set output out
set datafile separator comma
set title ttl
set xlabel 'x (m)'; set ylabel 'y (m)'
set size ratio -1
set xrange [0:3]; set yrange [0:0.7]
set cblabel 'speed (m/s)'
set palette rgb 33,13,10
set cbrange [0:1.5]
plot in every ::1 using ($2 == 0 ? $4 : 1/0):5:(sqrt($6**2 + $7**2)) with points pt 7 ps 0.35 lc palette notitle, \
     in every ::1 using ($2 != 0 ? $4 : 1/0):5 with points pt 7 ps 0.3 lc rgb 'black' notitle
