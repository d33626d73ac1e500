"""Write the built-in paper maps to maps/ as ROS map_server pairs (YAML + PGM).

Run from the repository root after installing hapf: ``python scripts/export_paper_maps.py``.
The files are committed; tests check that they equal ``hapf.paper_map(n)``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from PIL import Image

import hapf

# ROS map_server trinary convention: black (0) occupied, near-white (254) free.
OCCUPIED, FREE = 0, 254

YAML = """image: {image}
resolution: 1.0
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
"""


def export(number: int, out_dir: Path) -> list[Path]:
    """Write map ``number`` as map<number>.pgm and map<number>.yaml into ``out_dir``."""
    paper = hapf.paper_map(number)
    pixels = np.where(paper.occupancy, OCCUPIED, FREE).astype(np.uint8)
    image = out_dir / f"map{number}.pgm"
    Image.fromarray(pixels, mode="L").save(image)
    yaml = out_dir / f"map{number}.yaml"
    yaml.write_text(YAML.format(image=image.name))
    return [image, yaml]


def main() -> int:
    out_dir = Path(__file__).resolve().parent.parent / "maps"
    for number in (1, 2):
        for path in export(number, out_dir):
            print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
