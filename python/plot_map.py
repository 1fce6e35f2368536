#!/usr/bin/env python3
"""Heat-map of a behavior-performance map's rewards (what `mlei map plot` draws).

usage: plot_map.py MAP.txt OUT [--scale MIN MAX] [--title TITLE]

MAP.txt is a map in mlei's text format (docs/map-format.md; `mlei map convert` writes one from any
format): version 1 is a grid, version 2 a CVT (the cells are K centroids, a descriptor's cell its
nearest one). OUT's extension picks the format: .png, .svg or .pdf.

A grid of any dimension is drawn as nested 2-D grids, as in the figures of Cully et al. (Nature
2015): dimensions 0 and 1 place a cell inside a small grid (across, up), dimensions 2 and 3 place
the small grid inside a block, 4 and 5 the block, and so on; an unpaired last dimension runs across
only. Bin 0 is at the left and at the bottom. The gaps between grids grow with the nesting level so
the levels can be told apart.

A CVT is drawn in descriptor units: for 2 dimensions, the Voronoi cells of its centroids clipped to
the descriptor range (each pixel takes the colour of its nearest centroid, in the range-normalised
space as CellLayout::cell_of measures it); for 1 dimension the same as a strip; for more, the
centroids as points, projected on descriptor dimensions 0 and 1.

Filled cells are coloured by reward (viridis), empty ones light grey.
"""
import argparse
import sys
from collections import namedtuple
from pathlib import Path

import numpy as np

EMPTY_RGB = (205 / 255, 205 / 255, 205 / 255)
# Layout units: a cell is CELL units wide; the gap between grids of level l >= 1 is
# GAP * 3^(l - 1) units (half a cell between small grids, 1.5 cells between blocks, ...).
CELL, GAP = 2, 1


class MapFileError(Exception):
    pass


# The cells of a CVT map: centroids (K x dims, descriptor units) and the descriptor range (dims each).
Cvt = namedtuple("Cvt", "centroids lower upper")


def read_text_map(path):
    """The cells and {cell index: reward} of an mlei text map (checked as the C++ reader does): the
    cells are a grid's bins (a list, version 1) or a Cvt (version 2)."""
    lines = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            text = line.strip()
            if text and not text.startswith("#"):
                lines.append((number, text))
    if lines and lines[0][1] == "mlei-map-text 2":
        return read_cvt(path, lines)
    if not lines or lines[0][1] != "mlei-map-text 1":
        raise MapFileError(f"{path}: not an mlei text map (the first line must be 'mlei-map-text 1', "
                           "or 'mlei-map-text 2' for a CVT map)")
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


def numbers(path, number, values, count, what):
    """`count` finite numbers from the words of line `number`, or a MapFileError that names the line."""
    if len(values) != count:
        raise MapFileError(f"{path}: line {number}: expected {count} {what}, found {len(values)}")
    try:
        result = np.array([float(v) for v in values])
    except ValueError:
        raise MapFileError(f"{path}: line {number}: {what}: not a number in '{' '.join(values)}'") from None
    if not np.isfinite(result).all():
        raise MapFileError(f"{path}: line {number}: {what}: NaN or infinity in '{' '.join(values)}'")
    return result


def read_cvt(path, lines):
    """The Cvt and rewards of a version 2 text map, whose non-comment lines are `lines` (number, text)."""
    header = {}
    for number, text in lines[1:7]:
        key, _, value = text.partition(":")
        header[key.strip()] = (number, value.split())
    for key in ("dims", "centroids", "lower", "upper", "genome_size", "elites"):
        if key not in header:
            raise MapFileError(f"{path}: header line '{key}:' is missing")

    def count(key, least):
        number, values = header[key]
        if len(values) != 1 or not values[0].isdecimal() or int(values[0]) < least:
            raise MapFileError(f"{path}: line {number}: '{key}:' must be an integer >= {least}")
        return int(values[0])

    dims, k, genome_size, elites = count("dims", 1), count("centroids", 1), count("genome_size", 0), count("elites", 0)
    lower, upper = (numbers(path, *header[key], dims, f"'{key}:' values") for key in ("lower", "upper"))
    if not (lower < upper).all():
        raise MapFileError(f"{path}: line {header['upper'][0]}: each upper bound must exceed its lower bound")
    body = lines[7:]
    if len(body) != k + elites:
        raise MapFileError(f"{path}: expected {k} centroid lines and {elites} elite lines after the header, "
                           f"found {len(body)} lines in all")
    centroids = np.array([numbers(path, number, text.split(), dims, f"values (centroid {i})")
                          for i, (number, text) in enumerate(body[:k])])
    # CellLayout::validate refuses a centroid outside the range: it would own no part of the drawn box.
    outside = ((centroids < lower) | (centroids > upper)).any(axis=1)
    if outside.any():
        i = int(np.argmax(outside))
        raise MapFileError(f"{path}: line {body[i][0]}: centroid {i} is outside the descriptor range")
    rewards = {}
    width = 1 + dims + 1 + genome_size
    for number, text in body[k:]:
        values = text.split()
        if len(values) != width:
            raise MapFileError(f"{path}: line {number}: expected {width} values, found {len(values)}")
        if not values[0].isdecimal() or int(values[0]) >= k:
            raise MapFileError(f"{path}: line {number}: cell '{values[0]}' is not a centroid index (0 to {k - 1})")
        rewards[int(values[0])] = numbers(path, number, values[1:], width - 1, "values")[dims]
    return Cvt(centroids, lower, upper), rewards


def bin_indices(cell, bins):
    """Bin indices of a cell index, the last dimension varying fastest (CellLayout's order); of an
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


def cell_colours(cells, rewards, scale=None):
    """The RGB colour of each of `cells` cells (rows): filled ones by reward with viridis on `scale`
    (default: the lowest to the highest reward), empty ones EMPTY_RGB; and the scale (lo, hi)."""
    import matplotlib

    values = list(rewards.values())
    lo, hi = scale if scale else ((min(values), max(values)) if values else (0.0, 1.0))
    if not lo <= hi:
        raise ValueError("the colour scale's minimum exceeds its maximum")
    colours = np.tile(np.array(EMPTY_RGB), (cells, 1))
    filled = np.fromiter(rewards.keys(), dtype=int, count=len(rewards))
    if filled.size:
        r = np.fromiter(rewards.values(), dtype=float, count=len(rewards))
        t = (r - lo) / (hi - lo) if hi > lo else np.full(r.size, 0.5)  # one reward: the middle colour
        colours[filled] = matplotlib.colormaps["viridis"](np.clip(t, 0.0, 1.0))[..., :3]
    return colours, (lo, hi)


def render(bins, rewards, scale=None):
    """An RGB image (rows from the top) of the map in layout units, white between the grids, and
    the colour scale (lo, hi) used."""
    layout = NestedLayout(bins)
    # Every cell's bin indices, origin and colour at once (a loop over cells takes seconds on 5^6).
    cells = int(np.prod(bins))
    x, y = layout.origin(bin_indices(np.arange(cells), bins))
    colours, (lo, hi) = cell_colours(cells, rewards, scale)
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


def render_cvt(cvt, rewards, scale=None, pixels=600, tile=16):
    """An RGB image (rows from the top: row 0 at the upper bound of descriptor 1) of a 1-D or 2-D CVT
    map's Voronoi cells clipped to its range, pixels x pixels (1 x pixels in 1-D), and the colour
    scale (lo, hi): each pixel takes the colour of the cell of its centre, exact up to the pixel and
    without a Voronoi library."""
    colours, scale = cell_colours(len(cvt.centroids), rewards, scale)
    # A 1-D map is drawn as a 2-D one whose centroids and single row of pixels are all at 0 in
    # dimension 1 (its unit scale changes no distance).
    lower, span, centroids = cvt.lower, cvt.upper - cvt.lower, cvt.centroids
    one_d = lower.size == 1
    if one_d:
        lower, span = np.append(lower, 0.0), np.append(span, 1.0)
        centroids = np.column_stack([centroids, np.zeros(len(centroids))])
    u = (np.arange(pixels) + 0.5) / pixels  # pixel centres, range-normalised
    x, y = lower[0] + u * span[0], (np.zeros(1) if one_d else lower[1] + u[::-1] * span[1])
    # All pixels against all centroids is 3.6e9 distances for 10^4 centroids (half a minute). A
    # pixel of a tile is no farther from its nearest centroid than the centroid whose farthest
    # distance to the tile is least, so only the centroids whose least distance to the tile is
    # within that bound can own one of its pixels: a few dozen per tile on a CVT. The bounds are
    # taken in the range-normalised space, where CellLayout::cell_of measures distances.
    c = (centroids - lower) / span

    def near_far(axis, coord):  # tiles along one axis x centroids: their least and greatest distance on it
        ends = np.array([sorted((t[0], t[-1])) for t in (axis[i:i + tile] for i in range(0, axis.size, tile))])
        lo, hi = ends[:, :1], ends[:, 1:]
        return np.maximum(np.maximum(lo - coord, coord - hi), 0), np.maximum(abs(coord - lo), abs(coord - hi))
    (near_x, far_x), (near_y, far_y) = (near_far((v - lower[d]) / span[d], c[:, d]) for d, v in enumerate((x, y)))
    least = near_y[:, None] ** 2 + near_x[None] ** 2  # tiles (up, across) x centroids
    bound = (far_y[:, None] ** 2 + far_x[None] ** 2).min(axis=-1, keepdims=True)
    candidates = least <= bound * (1 + 1e-9)  # the margin keeps rounding from dropping a tie
    cell = np.empty((y.size, x.size), dtype=int)
    for i, j in np.ndindex(*bound.shape[:2]):
        rows, cols = slice(i * tile, (i + 1) * tile), slice(j * tile, (j + 1) * tile)
        points = np.stack(np.meshgrid(x[cols], y[rows]), axis=-1)
        k = np.flatnonzero(candidates[i, j])  # increasing: argmin's ties go to the lower index
        # The distance as CellLayout::nearest_centroid computes it, so that ties fall the same way.
        d2 = (((centroids[k] - points[..., None, :]) * (1.0 / span)) ** 2).sum(axis=-1)
        cell[rows, cols] = k[np.argmin(d2, axis=-1)]
    return colours[cell], scale


def draw_grid(plt, bins, rewards, scale):
    """The figure of a grid map: nested grids, a caption under them; (fig, ax, scale, subtitle)."""
    image, scale, layout = render(bins, rewards, scale)
    side = 7.0
    aspect = layout.height / layout.width
    fig, ax = plt.subplots(figsize=(side + 1.6, max(2.0, side * aspect) + 1.2))
    ax.imshow(image, interpolation="nearest", extent=(0, layout.width, 0, layout.height))
    ax.set_xticks([])
    ax.set_yticks([])
    for spine in ax.spines.values():
        spine.set_visible(False)
    ax.set_xlabel(caption(bins, len(rewards)), fontsize=8, loc="left")
    return fig, ax, scale, ""


def draw_cvt(plt, cvt, rewards, scale):
    """The figure of a CVT map in descriptor units, its axes labelled; the caption goes in the
    subtitle, the x label being taken; (fig, ax, scale, subtitle)."""
    dims, k = cvt.lower.size, len(cvt.centroids)
    lower, upper = cvt.lower, cvt.upper
    filled = f"{len(rewards)} of {k} cells filled"
    if dims <= 2:
        image, scale = render_cvt(cvt, rewards, scale)
        fig, ax = plt.subplots(figsize=(8.6, 8.2 if dims == 2 else 2.6))
        bottom, top = (lower[1], upper[1]) if dims == 2 else (0.0, 1.0)  # a strip of no unit in 1-D
        # aspect="auto": the two descriptors may have ranges of any units, the box fills the axes.
        ax.imshow(image, interpolation="nearest", aspect="auto", extent=(lower[0], upper[0], bottom, top))
        if dims == 2:
            ax.set_ylabel("descriptor 1")
        else:
            ax.set_yticks([])
        subtitle = f"Voronoi cells of {k} centroids (CVT) in the descriptor range; {filled}"
    else:
        colours, scale = cell_colours(k, rewards, scale)
        fig, ax = plt.subplots(figsize=(8.6, 8.2))
        # Filled centroids drawn last, over the empty ones they may hide in the projection.
        order = np.argsort(np.isin(np.arange(k), list(rewards)), kind="stable")
        ax.scatter(*cvt.centroids[order, :2].T, c=colours[order], s=float(np.clip(2e4 / k, 4, 200)),
                   edgecolors="none")
        ax.set_xlim(lower[0], upper[0])
        ax.set_ylim(lower[1], upper[1])
        ax.set_ylabel("descriptor 1")
        subtitle = f"{k} centroids of a {dims}-D CVT, projection on descriptor dimensions 0 and 1; {filled}"
    ax.set_xlabel("descriptor 0")
    return fig, ax, scale, "\n" + subtitle


def plot(map_path, out, scale=None, title=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    cells, rewards = read_text_map(map_path)
    draw = draw_cvt if isinstance(cells, Cvt) else draw_grid
    fig, ax, (lo, hi), subtitle = draw(plt, cells, rewards, scale)
    mappable = matplotlib.cm.ScalarMappable(norm=matplotlib.colors.Normalize(lo, hi), cmap="viridis")
    fig.colorbar(mappable, ax=ax, fraction=0.04, pad=0.02, label="reward")
    # Below the colour bar; on a CVT's axes, also below the x tick labels.
    anchor = (1.0, -0.01) if draw is draw_grid else (1.02, -0.05)
    ax.legend(handles=[Patch(facecolor=EMPTY_RGB, label="empty")], loc="upper left", bbox_to_anchor=anchor,
              frameon=False, fontsize=8)
    ax.set_title((title if title is not None else Path(map_path).name) + subtitle, fontsize=10)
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
