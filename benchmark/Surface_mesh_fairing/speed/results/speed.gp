set terminal pngcairo size 1100,900
set output 'speed_ns_per_vertex.png'
set xrange [7142.86:1.8e+06]
set title 'One iteration per vertex (lines: generated patch series; filled dots: other meshes)'
set xlabel 'number of vertices'
set ylabel 'ns per vertex per iteration'
set logscale xy
set grid
set key outside below left Left reverse maxrows 5
set datafile missing 'NaN'
set termoption noenhanced
set xtics ('1k' 1e3, '3k' 3e3, '10k' 1e4, '30k' 3e4, '100k' 1e5, '300k' 3e5, '1M' 1e6, '3M' 3e6)
plot \
  'speed_series.dat' using 1:2 with linespoints lc rgb '#000000' lw 2 dt 1 pt 6 title 'floor: uniform Laplacian, CSR flat arrays', \
  'speed_meshes.dat' using 1:2 with points lc rgb '#000000' lw 2 dt 1 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:3 with linespoints lc rgb '#d62728' lw 2 dt 1 pt 6 title 'fair_mesh curvature iteration (visitor-timed)', \
  'speed_meshes.dat' using 1:3 with points lc rgb '#d62728' lw 2 dt 1 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:4 with linespoints lc rgb '#ff7f0e' lw 2 dt 1 pt 6 title 'fair_mesh irregularity iteration (visitor-timed)', \
  'speed_meshes.dat' using 1:4 with points lc rgb '#ff7f0e' lw 2 dt 1 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:5 with linespoints lc rgb '#9467bd' lw 2 dt 1 pt 6 title 'fair_mesh curvature iteration (default visitor)', \
  'speed_meshes.dat' using 1:5 with points lc rgb '#9467bd' lw 2 dt 1 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:6 with linespoints lc rgb '#e377c2' lw 2 dt 1 pt 6 title 'fair_mesh irregularity iteration (default visitor)', \
  'speed_meshes.dat' using 1:6 with points lc rgb '#e377c2' lw 2 dt 1 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:7 with linespoints lc rgb '#1f77b4' lw 2 dt 1 pt 6 title 'Taubin lambda/mu on Surface_mesh', \
  'speed_meshes.dat' using 1:7 with points lc rgb '#1f77b4' lw 2 dt 1 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:8 with linespoints lc rgb '#2ca02c' lw 2 dt 1 pt 6 title 'floor: uniform Laplacian, CSR flat arrays (2 threads)', \
  'speed_meshes.dat' using 1:8 with points lc rgb '#2ca02c' lw 2 dt 1 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:9 with linespoints lc rgb '#8c564b' lw 2 dt 1 pt 6 title 'fair_mesh curvature iteration (visitor-timed) (2 threads)', \
  'speed_meshes.dat' using 1:9 with points lc rgb '#8c564b' lw 2 dt 1 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:10 with linespoints lc rgb '#17becf' lw 2 dt 1 pt 6 title 'fair_mesh irregularity iteration (visitor-timed) (2 threads)', \
  'speed_meshes.dat' using 1:10 with points lc rgb '#17becf' lw 2 dt 1 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:11 with linespoints lc rgb '#bcbd22' lw 2 dt 1 pt 6 title 'fair_mesh curvature iteration (default visitor) (2 threads)', \
  'speed_meshes.dat' using 1:11 with points lc rgb '#bcbd22' lw 2 dt 1 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:12 with linespoints lc rgb '#7f7f7f' lw 2 dt 1 pt 6 title 'fair_mesh irregularity iteration (default visitor) (2 threads)', \
  'speed_meshes.dat' using 1:12 with points lc rgb '#7f7f7f' lw 2 dt 1 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:13 with linespoints lc rgb '#393b79' lw 2 dt 1 pt 6 title 'Taubin lambda/mu on Surface_mesh (2 threads)', \
  'speed_meshes.dat' using 1:13 with points lc rgb '#393b79' lw 2 dt 1 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:14 with linespoints lc rgb '#000000' lw 2 dt 2 pt 6 title 'PMP::smooth_shape', \
  'speed_meshes.dat' using 1:14 with points lc rgb '#000000' lw 2 dt 2 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:15 with linespoints lc rgb '#d62728' lw 2 dt 2 pt 6 title 'PMP::tangential_relaxation', \
  'speed_meshes.dat' using 1:15 with points lc rgb '#d62728' lw 2 dt 2 pt 7 ps 1.3 notitle, \
  'speed_series.dat' using 1:16 with linespoints lc rgb '#ff7f0e' lw 2 dt 2 pt 6 title 'PMP::angle_and_area_smoothing, angle only', \
  'speed_meshes.dat' using 1:16 with points lc rgb '#ff7f0e' lw 2 dt 2 pt 7 ps 1.3 notitle, \
  'speed_meshes.dat' using 1:3:17 with labels left offset 1,0 font ',9' notitle
