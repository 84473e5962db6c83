# Fig. 3: free surface at t = 1.0 s for the 70 kg block. Set in, out.
set terminal pngcairo size 1000,420 noenhanced
set output out
set datafile separator comma
set xlabel 'x (m)'; set ylabel 'eta (m)'
set grid
plot in every ::1 using 1:2 with lines lw 2 title 'sphcoast, M = 70 kg, t = 1.0 s'
