# Fig. 6: net x-force on the column and x-velocity in front of it against the Yeh & Petroff data.
# Set dir (the results folder, with compare.sh's CSVs), fs, vs (time shifts, for the titles), h.
set terminal pngcairo size 1000,800 noenhanced
set output dir.'/fig6.png'
set datafile separator comma
set multiplot layout 2,1
set grid
set xrange [0:3]
set xlabel 't (s), simulation shifted by the bore arrival'
set ylabel 'Fx (N)'
set title sprintf('net x-force on the column (h = %s m; shift %s s)', h, fs)
plot dir.'/ref_force_anuga_sorted.csv' every ::1 using 1:2 with points pt 7 ps 0.4 lc rgb 'gray60' title 'data (ANUGA set)', \
     dir.'/ref_force_raad_bidoae_sorted.csv' every ::1 using 1:2 with points pt 6 ps 0.4 lc rgb 'gray30' title 'data (Raad & Bidoae)', \
     dir.'/ref_force_anuga_binned.csv' every ::1 using 1:2 with linespoints lw 1 pt 5 ps 0.5 lc rgb 'black' title 'data, binned', \
     dir.'/force_sim.csv' every ::1 using 2:3 with lines lw 1 lc rgb '#9090ff' title 'SPH, every step', \
     dir.'/force_sim_binned.csv' every ::1 using 1:2 with lines lw 2 lc rgb 'blue' title 'SPH, binned'
set ylabel 'vx (m/s)'
set title sprintf('x-velocity at z = 0.026 m (shift %s s)', vs)
plot dir.'/ref_velocity_raad_bidoae_sorted.csv' every ::1 using 1:2 with points pt 7 ps 0.5 lc rgb 'black' title 'data (Raad & Bidoae)', \
     dir.'/velocity_sim_paper.csv' every ::1 using 2:3 with lines lw 2 lc rgb 'blue' title 'SPH at (0.754, 0.31) (the paper)', \
     dir.'/velocity_sim_pysph.csv' every ::1 using 2:3 with lines lw 2 lc rgb 'red' title 'SPH at (0.814, 0.305) (PySPH)'
unset multiplot
