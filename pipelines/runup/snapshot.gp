# Fig. 4-style snapshot of the run-up: particles coloured by speed over the ramp, the plain and
# the cliff (CSV from `sphpost csv`). Set in, out, ttl.
set terminal pngcairo size 1400,460 noenhanced
set output out
set datafile separator comma
set title ttl
set xlabel 'x (m)'; set ylabel 'y (m)'
set size ratio -1
set xrange [2.4:4.6]; set yrange [0:0.75]
set cblabel 'speed (m/s)'
set palette rgb 33,13,10
set cbrange [0:1.5]
set object 1 polygon from 3.0,0 to 3.98,0.21 to 4.5,0.21 to 4.5,0 to 3.0,0 fs solid 0.25 fc rgb '#c08050' behind
set arrow 1 from 4.5,0 to 4.5,0.75 nohead lw 2 lc rgb 'black'
plot in every ::1 using ($2 == 0 ? $4 : 1/0):5:(sqrt($6**2 + $7**2)) with points pt 7 ps 0.45 lc palette notitle
