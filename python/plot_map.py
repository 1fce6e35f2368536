#!/usr/bin/env python3
"""Heat-map of a behavior-performance map's rewards (what `mlei map plot` draws).

usage: plot_map.py MAP.txt OUT [--scale MIN MAX] [--title TITLE]

MAP.txt is a map in mlei's text format (docs/map-format.md; `mlei map convert` writes one from any
format). OUT's extension picks the format: .png, .svg or .pdf.

A grid of any dimension is drawn as nested 2-D grids, as in the figures of Cully et al. (Nature
2015): dimensions 0 and 1 place a cell inside a small grid (across, up), dimensions 2 and 3 place
the small grid inside a block, 4 and 5 the block, and so on; an unpaired last dimension runs across
only. Bin 0 is at the left and at the bottom. The gaps between grids grow with the nesting level so
the levels can be told apart. Filled cells are coloured by reward (viridis), empty ones light grey.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

EMPTY_RGB = (205 / 255, 205 / 255, 205 / 255)
# Layout units: a cell is CELL units wide; the gap between grids of level l >= 1 is
# GAP * 3^(l - 1) units (half a cell between small grids, 1.5 cells between blocks, ...).
CELL, GAP = 2, 1


class MapFileError(Exception):
    pass


def read_text_map(path):
    """The grid's bins and {cell index: reward} of an mlei text map (checked as the C++ reader does)."""
    lines = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            text = line.strip()
            if text and not text.startswith("#"):
                lines.append((number, text))
    if not lines or lines[0][1] != "mlei-map-text 1":
        raise MapFileError(f"{path}: not an mlei text map (the first line must be 'mlei-map-text 1')")
    header = {}
    for number, text in lines[1:8]:
        key, _, value = text.partition(":")
        header[key.strip()] = (number, value.split())
    for key in ("dims", "bins", "genome_size", "elites"):
        if key not in header:
            raise MapFileError(f"{path}: header line '{key}:' is missing")
    dims = int(header["dims"][1][0])
    bins = [int(b) for b in header["bins"][1]]
    genome_size = int(header["genome_size"][1][0])
    if len(bins) != dims or dims < 1 or min(bins) < 1:
        raise MapFileError(f"{path}: line {header['bins'][0]}: expected {dims} positive bin counts")
    rewards = {}
    width = 1 + dims + 1 + genome_size
    for number, text in lines[8:]:
        values = text.split()
        if len(values) != width:
            raise MapFileError(f"{path}: line {number}: expected {width} values, found {len(values)}")
        rewards[int(values[0])] = float(values[1 + dims])
    return bins, rewards


def bin_indices(cell, bins):
    """Bin indices of a cell index, the last dimension varying fastest (GridShape's order); of an
    array of cell indices, one array per dimension."""
    index = np.unravel_index(cell, bins)
    return [int(i) for i in index] if np.isscalar(cell) else np.array(index)


class NestedLayout:
    """Where each cell of a grid with these bins goes, in layout units (y up, bin 0 at the bottom)."""

    def __init__(self, bins):
        self.bins = list(bins)
        self.levels = (len(self.bins) + 1) // 2
        self.cell_w = CELL
        # A 1-D map is a single row: make it tall enough to be seen.
        self.cell_h = CELL if len(self.bins) > 1 else max(CELL, CELL * self.bins[0] // 10)
        self.extent = []  # (width, height) of one grid of each level
        for level in range(self.levels):
            nx, ny = self._bins(2 * level), self._bins(2 * level + 1)
            inner_w, inner_h = (self.cell_w, self.cell_h) if level == 0 else self.extent[level - 1]
            g = 0 if level == 0 else self.gap(level)
            self.extent.append((nx * inner_w + (nx - 1) * g, ny * inner_h + (ny - 1) * g))
        self.width, self.height = self.extent[-1]

    def _bins(self, dim):
        return self.bins[dim] if dim < len(self.bins) else 1

    @staticmethod
    def gap(level):
        return GAP * 3 ** (level - 1)

    def steps(self, level):
        """How far one bin of the dimensions of `level` moves a cell: (across, up)."""
        if level == 0:
            return self.cell_w, self.cell_h
        return self.extent[level - 1][0] + self.gap(level), self.extent[level - 1][1] + self.gap(level)

    def origin(self, bin_index):
        """Lower-left corner (x, y) of the cell with these bin indices (or arrays of corners, given
        one array of indices per dimension)."""
        x = y = 0
        for level in range(self.levels):
            step_w, step_h = self.steps(level)
            x += bin_index[2 * level] * step_w
            if 2 * level + 1 < len(bin_index):
                y += bin_index[2 * level + 1] * step_h
        return x, y


def render(bins, rewards, scale=None):
    """An RGB image (rows from the top) of the map in layout units, white between the grids, and
    the colour scale (lo, hi) used."""
    import matplotlib

    layout = NestedLayout(bins)
    values = list(rewards.values())
    lo, hi = scale if scale else ((min(values), max(values)) if values else (0.0, 1.0))
    if not lo <= hi:
        raise ValueError("the colour scale's minimum exceeds its maximum")
    # Every cell's bin indices, origin and colour at once (a loop over cells takes seconds on 5^6).
    cells = int(np.prod(bins))
    x, y = layout.origin(bin_indices(np.arange(cells), bins))
    colours = np.tile(np.array(EMPTY_RGB), (cells, 1))
    filled = np.fromiter(rewards.keys(), dtype=int, count=len(rewards))
    if filled.size:
        r = np.fromiter(rewards.values(), dtype=float, count=len(rewards))
        t = (r - lo) / (hi - lo) if hi > lo else np.full(r.size, 0.5)  # one reward: the middle colour
        colours[filled] = matplotlib.colormaps["viridis"](np.clip(t, 0.0, 1.0))[..., :3]
    image = np.ones((layout.height, layout.width, 3))
    top = layout.height - y - layout.cell_h
    for dy in range(layout.cell_h):
        for dx in range(layout.cell_w):
            image[top + dy, x + dx] = colours
    return image, (lo, hi), layout


def caption(bins, filled):
    names = ["cells in a small grid", "small grids in a block", "blocks"]
    lines = []
    for level in range((len(bins) + 1) // 2):
        where = f"d{2 * level} across" + (f", d{2 * level + 1} up" if 2 * level + 1 < len(bins) else "")
        name = names[level] if level < len(names) else f"grids of level {level + 1}"
        lines.append(f"{where}: {name}")
    lines.append(f"bin 0 at left / bottom; {filled} of {int(np.prod(bins))} cells filled")
    return "\n".join(lines)


def plot(map_path, out, scale=None, title=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    bins, rewards = read_text_map(map_path)
    image, (lo, hi), layout = render(bins, rewards, scale)
    side = 7.0
    aspect = layout.height / layout.width
    fig, ax = plt.subplots(figsize=(side + 1.6, max(2.0, side * aspect) + 1.2))
    ax.imshow(image, interpolation="nearest", extent=(0, layout.width, 0, layout.height))
    ax.set_xticks([])
    ax.set_yticks([])
    for spine in ax.spines.values():
        spine.set_visible(False)
    mappable = matplotlib.cm.ScalarMappable(norm=matplotlib.colors.Normalize(lo, hi), cmap="viridis")
    fig.colorbar(mappable, ax=ax, fraction=0.04, pad=0.02, label="reward")
    ax.legend(handles=[Patch(facecolor=EMPTY_RGB, label="empty")], loc="upper left", bbox_to_anchor=(1.0, -0.01),
              frameon=False, fontsize=8)
    ax.set_title(title if title is not None else Path(map_path).name, fontsize=10)
    ax.set_xlabel(caption(bins, len(rewards)), fontsize=8, loc="left")
    fig.savefig(out, dpi=150, bbox_inches="tight")
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("map", help="a map in mlei's text format")
    parser.add_argument("out", help="the figure to write (.png, .svg or .pdf)")
    parser.add_argument("--scale", nargs=2, type=float, metavar=("MIN", "MAX"), help="colour scale")
    parser.add_argument("--title", help="drawn above the map (default: the map's file name)")
    args = parser.parse_args(argv)
    try:
        plot(args.map, args.out, tuple(args.scale) if args.scale else None, args.title)
    except (MapFileError, ValueError, OSError) as e:
        print(f"plot_map.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
