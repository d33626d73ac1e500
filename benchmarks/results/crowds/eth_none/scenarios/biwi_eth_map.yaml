image: biwi_eth_map.pgm
resolution: 0.05
origin: [-8.690000000000001, -4.17, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
