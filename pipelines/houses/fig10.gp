# Fig. 10: front-wall horizontal force and roof uplift, three designs. Set in, out.
set terminal pngcairo size 1100,800 noenhanced
set output out
set datafile separator comma
set multiplot layout 2,1
set grid
set xlabel 't (s)'
set ylabel 'front wall Fx (N)'
set key top left
plot for [d in "traditional original modified"] in using (strcol(1) eq d ? $2 : 1/0):3 with lines lw 2 title d
set ylabel 'roof Fz (N)'
plot for [d in "traditional original modified"] in using (strcol(1) eq d ? $2 : 1/0):4 with lines lw 2 title d
unset multiplot
