set terminal pngcairo size 900,560 noenhanced
set output "legged-time-all.png.tmp"
set datafile missing '-'
set title "legged: time to the end of ALL"
set logscale y
set ylabel 'seconds (log)'
set xlabel 'instance'
set key outside right
set offsets 0.3, 0.3, 0, 0
set grid ytics
plot for [k=2:3] "legged-time-all.dat" using 0:k:xtic(1) with linespoints title columnheader(k)
set terminal svg size 900,560 noenhanced
set output "legged-time-all.svg.tmp"
replot
unset output
reset
set terminal pngcairo size 900,560 noenhanced
set output "legged-cactus.png.tmp"
set title "legged: instances whose ALL run finished, by time"
set datafile missing '-'
set logscale y
set ylabel 'seconds (log)'
set xlabel 'instances solved'
set key outside right
set xtics 1
set xrange [0:20]
set grid
names = "INT PRE+INT"
plot for [k=0:1] "legged-cactus.dat" index k using 1:2 with linespoints title word(names, k+1)
set terminal svg size 900,560 noenhanced
set output "legged-cactus.svg.tmp"
replot
unset output
reset
set terminal pngcairo size 900,560 noenhanced
set output "legged-check-effort.png.tmp"
set datafile missing '-'
set title "legged: low-level checks computed (mean per instance)"
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set logscale y
set ylabel 'checks (log)'
set xtics rotate by -30
set key top left
set grid ytics
plot "legged-check-effort.dat" using 2:xtic(1) title 'FIRST', '' using 3 title 'ALL'
set terminal svg size 900,560 noenhanced
set output "legged-check-effort.svg.tmp"
replot
unset output
reset
set terminal pngcairo size 900,560 noenhanced
set output "manipulation-time-all.png.tmp"
set datafile missing '-'
set title "manipulation: time to the end of ALL"
set logscale y
set ylabel 'seconds (log)'
set xlabel 'instance'
set key outside right
set offsets 0.3, 0.3, 0, 0
set grid ytics
plot for [k=2:3] "manipulation-time-all.dat" using 0:k:xtic(1) with linespoints title columnheader(k)
set terminal svg size 900,560 noenhanced
set output "manipulation-time-all.svg.tmp"
replot
unset output
reset
set terminal pngcairo size 900,560 noenhanced
set output "manipulation-cactus.png.tmp"
set title "manipulation: instances whose ALL run finished, by time"
set datafile missing '-'
set logscale y
set ylabel 'seconds (log)'
set xlabel 'instances solved'
set key outside right
set xtics 1
set xrange [0:10]
set grid
names = "INT PRE"
plot for [k=0:1] "manipulation-cactus.dat" index k using 1:2 with linespoints title word(names, k+1)
set terminal svg size 900,560 noenhanced
set output "manipulation-cactus.svg.tmp"
replot
unset output
reset
set terminal pngcairo size 900,560 noenhanced
set output "manipulation-check-effort.png.tmp"
set datafile missing '-'
set title "manipulation: low-level checks computed (mean per instance)"
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set logscale y
set ylabel 'checks (log)'
set xtics rotate by -30
set key top left
set grid ytics
plot "manipulation-check-effort.dat" using 2:xtic(1) title 'FIRST', '' using 3 title 'ALL'
set terminal svg size 900,560 noenhanced
set output "manipulation-check-effort.svg.tmp"
replot
unset output
reset
