# Left: y_free against sqrt(alpha - alpha_n) on log axes, shooting points and the law
# c_n sqrt(d) (1 + d_n d), d = alpha - alpha_n. Right: how far the points lie from the leading term and from
# the corrected law; the floor near 1e-9 on the left of it is the 15 digits of alpha_n in critical --json.
set datafile separator ","
set linetype 1 lc rgb "#1b6ca8"
set linetype 2 lc rgb "#d1495b"
set linetype 3 lc rgb "#2a9d8f"
set linetype 4 lc rgb "#8c5fbf"
set linetype 5 lc rgb "#e07b00"
set multiplot layout 1,2
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set grid
set key top left box opaque width 1
set xlabel "sqrt(alpha - alpha_n)"
set ylabel "y_{free} / l"
set title "near-onset law, modes 1-5 (points: shooting; lines: c_n sqrt(d) (1 + d_n d))"
plot for [n=1:5] "onset_law.csv" using ($1==n ? $4 : NaN):5 with points pt 7 ps 0.7 lt n title sprintf("mode %d", n), \
     for [n=1:5] "onset_law.csv" using ($1==n ? $4 : NaN):7 with lines lt n lw 1.5 notitle
set xlabel "alpha - alpha_n"
set ylabel "|y_{free} / law - 1|"
set title "relative deviation: dashed c_n sqrt(d) only, solid with d_n"
set key bottom right box opaque width 1
plot for [n=1:5] "onset_law.csv" using ($1==n ? $3 : NaN):(abs($5/$6 - 1)) with linespoints pt 6 ps 0.5 lt n dt 2 notitle, \
     for [n=1:5] "onset_law.csv" using ($1==n ? $3 : NaN):($8 > 0 ? $8 : 1e-17) with linespoints pt 7 ps 0.5 lt n title sprintf("mode %d", n)
unset multiplot
