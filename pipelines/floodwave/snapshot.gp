# Fig. 5-style water-surface view: fluid particles in perspective, coloured by height, the
# column in black (CSV from `sphpost csv`). Set in, out, ttl.
set terminal pngcairo size 1200,700 noenhanced
set output out
set datafile separator comma
set title ttl
set view 50, 30, 1.9, 1.6
set view equal xyz
set xrange [0:1.6]; set yrange [0:0.61]; set zrange [0:0.45]
set xlabel 'x (m)'; set ylabel 'y (m)'; set zlabel 'z (m)'
set xyplane at 0
set cblabel 'z (m)'
set palette rgb 33,13,10
set cbrange [0:0.2]
splot in every ::1 using ($2 == 0 ? $4 : 1/0):5:6:6 with points pt 7 ps 0.3 lc palette notitle, \
      in every ::1 using ($2 != 0 && $6 < 0.4 ? $4 : 1/0):5:6 with points pt 7 ps 0.2 lc rgb 'black' notitle
