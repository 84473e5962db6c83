# Fig. 2: sinking velocity of the block against eq. (11). Set in, out.
set terminal pngcairo size 800,560 noenhanced
set output out
set datafile separator comma
set xlabel 'Z / d'; set ylabel 'V / sqrt(g d)'
set xrange [1:0]
set grid
set key top left
plot in every ::1 using 4:5 with lines lw 1 title 'sphcoast', in every ::1 using 4:6 with lines lw 2 dt 2 title 'eq. (11)'
