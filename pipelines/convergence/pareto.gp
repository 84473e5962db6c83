# Error against CPU time for the runs of the convergence study, with the Pareto front (the runs
# no cheaper run beats) per case. Usage: gnuplot -e "in='pareto.dat'; front='pareto_front.dat'; out='pareto.png'" pareto.gp
# pareto.dat: case cpu_s relative_error label
set terminal pngcairo size 1100,750 font ",10" noenhanced
set output out
set logscale xy
set xlabel "CPU time of the run (s, one thread)"
set ylabel "relative error against the extrapolated (or finest) value"
set title "Speed against accuracy: solitary A/d (Section 3) and house front-wall peak force (Section 6)"
set grid
set key top right
plot in using (strcol(1) eq "solitary" ? $2 : 1/0):3 with points pt 7 ps 1.2 lc rgb "#1f77b4" title "solitary wave A/d", \
     in using (strcol(1) eq "house" ? $2 : 1/0):3 with points pt 5 ps 1.2 lc rgb "#d62728" title "house front-wall peak", \
     in using 2:3:4 with labels font ",7" offset 0.6,0.6 left notitle, \
     front using (strcol(1) eq "solitary" ? $2 : 1/0):3 with steps lw 1.5 lc rgb "#1f77b4" title "Pareto front (solitary)", \
     front using (strcol(1) eq "house" ? $2 : 1/0):3 with steps lw 1.5 lc rgb "#d62728" title "Pareto front (house)"
