# Surge front of the 2D dam break against the measurements (T = t sqrt(2g/a), Z = x/a).
# Called by Makefile.cases with out, sim and ref set.
set terminal pngcairo size 800,560 noenhanced
set output out
set xlabel 'T = t sqrt(2g/a)'
set ylabel 'Z = front / a'
set key top left
set grid
set datafile separator comma
refcsv = '< grep -v "^#" '.ref." | tr ' ' ','"
plot refcsv using (strcol(1) eq 'ko' ? $2 : 1/0):3 with points pt 7 title 'Koshizuka & Oka (1996)', \
     refcsv using (strcol(1) eq 'mm' ? $2 : 1/0):3 with points pt 5 title 'Martin & Moyce (1952)', \
     sim using 2:3 with lines lw 2 title 'sphcoast (h = a/20)' 
