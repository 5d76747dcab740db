# plots/ch3freq.gp: Tables 3.3/3.4 against delta0, with the delta0 -> 0
# natural frequencies at 0.  Variables: t33, t34 (tables), f0 (the
# scripts/ch3-f0 files of both cases, blank-separated), out.
set terminal pngcairo size 640, 380 font ",9"
set output out
set xlabel "delta0 [deg]"
set ylabel "f [Hz]"
set xrange [-2:42]
set key outside right
plot t33 u 1:3 w lp pt 7 lc 1 t "torsional, super 3-DOF", \
     t34 u 1:2 w p pt 6 ps 1.6 lc 1 t "torsional, case I 2-DOF", \
     t33 u 1:4 w lp pt 7 lc 2 t "torsional, sub 3-DOF", \
     t34 u 1:3 w p pt 6 ps 1.6 lc 2 t "torsional, case II 2-DOF", \
     t33 u 1:2 w lp pt 5 lc 3 t "lateral, super 3-DOF", \
     t33 u 1:5 w lp pt 4 lc 4 t "sub lateral band (= 4x line)", \
     for [i = 1:words(f0)] word(f0, i) u (0):3 w p pt 9 ps 1.8 lc rgb "black" t (i == 1 ? "natural, delta0 -> 0" : "")
