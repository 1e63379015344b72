# Common PNG terminal: pngcairo when the gnuplot build has it, else libgd png.
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size 1000,700 enhanced font "Sans,11"
} else {
    set terminal png size 1000,700 enhanced
}
set output out
set grid
