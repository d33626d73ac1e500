image: crowds_zara01_map.pgm
resolution: 0.05
origin: [-1.139538367682, -1.37469588555, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
