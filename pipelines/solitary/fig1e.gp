# Fig. 1e: simulated free surface with the crest near x = ct = 1.6 m against eq. (9), with
# the paper's A = 0.1 m and with the amplitude we measured. Set in, out, A, d.
set terminal pngcairo size 1000,420 noenhanced
set output out
set datafile separator comma
set xlabel 'x (m)'; set ylabel 'eta (m)'
set key top right
set grid
stats in every ::1 using 1:2 nooutput
# crest position: x at the highest point of the profile
xc = STATS_pos_max_y
k(a) = sqrt(3 * a / (4 * d**3))
eq9(x, a) = d + a / cosh(k(a) * (x - xc))**2
plot in every ::1 using 1:2 with lines lw 2 title 'sphcoast', \
     eq9(x, 0.1) with linespoints pt 5 pi 20 title 'eq. (9), A = 0.1 m (paper)', \
     eq9(x, A) dt 2 lw 2 title sprintf('eq. (9), A = %.3f m (measured)', A)
