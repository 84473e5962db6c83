# Fig. 9-style side view: fluid particles in the slab y = 0.15-0.25 m coloured by speed, house
# particles in black. Set in, out, ttl. (CSV from `sphpost csv`: id,kind,tag,x,y,z,vx,vy,vz,rho,p)
set terminal pngcairo size 1200,420 noenhanced
set output out
set datafile separator comma
set title ttl
set xlabel 'x (m)'; set ylabel 'z (m)'
set size ratio -1
set xrange [3.5:4.8]; set yrange [0.1:0.55]
set palette rgb 33,13,10
set cbrange [0:1.5]
set cblabel 'speed (m/s)'
plot in every ::1 using ($2 == 0 && $5 > 0.15 && $5 < 0.25 ? $4 : 1/0):6:(sqrt($7**2 + $8**2 + $9**2)) with points pt 7 ps 0.4 lc palette notitle, \
     in every ::1 using ($2 == 1 && $5 > 0.15 && $5 < 0.25 ? $4 : 1/0):6 with points pt 7 ps 0.25 lc rgb 'black' notitle
