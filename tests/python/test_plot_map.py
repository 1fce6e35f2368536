"""python/plot_map.py: the nested layout, the colours, the text-map readers (grid and CVT), the CVT
raster and the files it writes."""
import os
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, os.environ.get("MLEI_PYTHON_DIR", str(Path(__file__).resolve().parents[2] / "python")))
import plot_map  # noqa: E402

import matplotlib  # noqa: E402
import numpy as np  # noqa: E402


def text_map(bins, elites, genome_size=1):
    """An mlei text map; elites are (cell, reward) with a descriptor at the cell's lower corner."""
    lines = ["mlei-map-text 1", f"dims: {len(bins)}", "bins: " + " ".join(map(str, bins)),
             "lower: " + " ".join("0" for _ in bins), "upper: " + " ".join("1" for _ in bins), "binning: floor",
             f"genome_size: {genome_size}", f"elites: {len(elites)}", "# cell, descriptor, reward, genome"]
    for cell, reward in elites:
        descriptor = [(b + 0.5) / n for b, n in zip(plot_map.bin_indices(cell, bins), bins)]
        lines.append(" ".join(map(str, [cell, *descriptor, reward, *([0.5] * genome_size)])))
    return "\n".join(lines) + "\n"


def cvt_map(centroids, elites, lower=None, upper=None, genome_size=1):
    """An mlei text map of version 2 (a CVT); elites are (cell, reward) with the centroid as descriptor."""
    dims = len(centroids[0])
    lower, upper = lower or [0] * dims, upper or [1] * dims
    lines = ["mlei-map-text 2", f"dims: {dims}", f"centroids: {len(centroids)}", "lower: " + " ".join(map(str, lower)),
             "upper: " + " ".join(map(str, upper)), f"genome_size: {genome_size}", f"elites: {len(elites)}",
             f"# centroids ({len(centroids)} lines of {dims} values)"]
    lines += [" ".join(map(str, c)) for c in centroids]
    lines.append("# cell, descriptor, reward, genome")
    lines += [" ".join(map(str, [cell, *centroids[cell], reward, *([0.5] * genome_size)])) for cell, reward in elites]
    return "\n".join(lines) + "\n"


# The example of docs/map-format.md's text format, version 2.
CVT_EXAMPLE = """mlei-map-text 2
dims: 2
centroids: 3
lower: 0 0
upper: 1 1
genome_size: 2
elites: 2
# centroids (3 lines of 2 values)
0.1 0.2
0.5 0.5
0.9 0.7
# cell, descriptor (2), reward, genome (2)
0 0.12 0.18 1.5 0.3 0.4
2 0.88 0.71 -0.5 0.1 0.2
"""


class Layout(unittest.TestCase):
    def test_six_dimensions_as_in_the_nature_figure(self):
        # Cells 2 units, small grids 10, gaps 1 between small grids and 3 between blocks.
        layout = plot_map.NestedLayout([5] * 6)
        self.assertEqual(layout.width, 5 * (5 * 10 + 4 * 1) + 4 * 3)  # 282
        self.assertEqual(layout.height, 282)
        self.assertEqual(layout.origin([0, 0, 0, 0, 0, 0]), (0, 0))  # bin 0 at the bottom left
        self.assertEqual(layout.origin([1, 0, 0, 0, 0, 0]), (2, 0))
        self.assertEqual(layout.origin([0, 1, 0, 0, 0, 0]), (0, 2))
        self.assertEqual(layout.origin([0, 0, 1, 0, 0, 0]), (11, 0))
        self.assertEqual(layout.origin([0, 0, 0, 1, 0, 0]), (0, 11))
        self.assertEqual(layout.origin([0, 0, 0, 0, 1, 0]), (57, 0))
        self.assertEqual(layout.origin([4] * 6), (280, 280))

    def test_odd_dimension_runs_across(self):
        layout = plot_map.NestedLayout([2, 3, 4])
        self.assertEqual((layout.width, layout.height), (4 * 4 + 3 * 1, 6))
        self.assertEqual(layout.origin([1, 2, 3]), (3 * 5 + 2, 4))
        self.assertEqual(plot_map.NestedLayout([7]).width, 14)

    def test_cell_order_is_the_grids(self):
        # CellLayout: the last dimension varies fastest.
        self.assertEqual(plot_map.bin_indices(5, [2, 3]), [1, 2])
        self.assertEqual(plot_map.bin_indices(1, [2, 3]), [0, 1])


class Render(unittest.TestCase):
    def test_every_cell_in_its_colour(self):
        bins, rewards = [2, 3], {0: 0.0, 3: 1.0, 5: 2.0}
        image, scale, layout = plot_map.render(bins, rewards)
        self.assertEqual(scale, (0.0, 2.0))
        viridis = matplotlib.colormaps["viridis"]
        for cell in range(6):
            x, y = layout.origin(plot_map.bin_indices(cell, bins))
            top = layout.height - y - layout.cell_h
            block = image[top:top + layout.cell_h, x:x + layout.cell_w]
            expected = viridis(rewards[cell] / 2.0)[:3] if cell in rewards else plot_map.EMPTY_RGB
            np.testing.assert_allclose(block.reshape(-1, 3), np.tile(expected, (4, 1)), err_msg=f"cell {cell}")

    def test_a_single_reward_takes_the_middle_colour(self):
        image, scale, layout = plot_map.render([2, 3, 4], {0: 1.0})  # also: an odd dimension, runs across
        self.assertEqual(scale, (1.0, 1.0))
        np.testing.assert_allclose(image[-1, 0], matplotlib.colormaps["viridis"](0.5)[:3])

    def test_given_scale_clips(self):
        image, scale, _ = plot_map.render([1, 2], {0: -5.0, 1: 5.0}, scale=(0.0, 1.0))
        viridis = matplotlib.colormaps["viridis"]
        np.testing.assert_allclose(image[-1, 0], viridis(0.0)[:3])  # bottom left: cell 0, clipped to the low end
        with self.assertRaises(ValueError):
            plot_map.render([1, 2], {0: 1.0}, scale=(1.0, 0.0))


class RenderCvt(unittest.TestCase):
    def pixel(self, image, point, lower, upper):
        """The pixel of the image of a 2-D CVT whose square holds this descriptor (row 0 at the top)."""
        rows, cols = image.shape[:2]
        u = (np.asarray(point, float) - lower) / (np.asarray(upper, float) - lower)
        return image[min(rows - 1, int((1 - u[1]) * rows)), min(cols - 1, int(u[0] * cols))]

    def test_filled_cells_in_their_colour_empty_ones_grey(self):
        # Descriptor units other than [0, 1], and unequal, so the range normalisation is exercised.
        lower, upper = np.array([-2.0, 10.0]), np.array([2.0, 30.0])
        centroids = np.array([[-1.5, 12.0], [0.0, 20.0], [1.5, 28.0], [1.0, 11.0], [-1.0, 27.0]])
        rewards = {0: 0.0, 2: 4.0, 4: 1.0}
        image, scale = plot_map.render_cvt(plot_map.Cvt(centroids, lower, upper), rewards)
        self.assertEqual(scale, (0.0, 4.0))
        viridis = matplotlib.colormaps["viridis"]
        for k, centroid in enumerate(centroids):
            expected = viridis(rewards[k] / 4.0)[:3] if k in rewards else plot_map.EMPTY_RGB
            for offset in ([0, 0], [0.05, 0.3], [-0.05, -0.3]):  # at and near the centroid
                np.testing.assert_allclose(self.pixel(image, centroid + offset, lower, upper), expected,
                                           err_msg=f"centroid {k}")

    def test_every_pixel_is_its_nearest_centroids(self):
        # Against all pixels x all centroids (the tiles only skip centroids that cannot be nearest).
        rng = np.random.default_rng(1)
        lower, upper = np.array([0.0, -1.0]), np.array([1.0, 3.0])
        centroids = lower + rng.random((300, 2)) * (upper - lower)
        rewards = {k: float(k) for k in range(0, 300, 2)}
        image, _ = plot_map.render_cvt(plot_map.Cvt(centroids, lower, upper), rewards, pixels=90, tile=7)
        u = (np.arange(90) + 0.5) / 90
        x, y = np.meshgrid(lower[0] + u * (upper[0] - lower[0]), lower[1] + u[::-1] * (upper[1] - lower[1]))
        points = np.stack([x.ravel(), y.ravel()], axis=-1)
        d2 = (((centroids[None] - points[:, None]) * (1.0 / (upper - lower))) ** 2).sum(axis=-1)
        colours, _ = plot_map.cell_colours(300, rewards)
        np.testing.assert_allclose(image.reshape(-1, 3), colours[d2.argmin(axis=1)])

    def test_one_dimension_is_a_strip_and_one_reward_the_middle_colour(self):
        cvt = plot_map.Cvt(np.array([[0.1], [0.6]]), np.array([0.0]), np.array([1.0]))
        image, scale = plot_map.render_cvt(cvt, {1: 3.0}, pixels=100)
        self.assertEqual((image.shape, scale), ((1, 100, 3), (3.0, 3.0)))
        np.testing.assert_allclose(image[0, 30], plot_map.EMPTY_RGB)  # 0.305: still centroid 0's (< 0.35)
        np.testing.assert_allclose(image[0, 40], matplotlib.colormaps["viridis"](0.5)[:3])

    def test_given_scale_clips(self):
        cvt = plot_map.Cvt(np.array([[0.25, 0.5], [0.75, 0.5]]), np.zeros(2), np.ones(2))
        image, scale = plot_map.render_cvt(cvt, {0: -5.0, 1: 5.0}, scale=(0.0, 1.0), pixels=10)
        np.testing.assert_allclose(image[5, 0], matplotlib.colormaps["viridis"](0.0)[:3])
        np.testing.assert_allclose(image[5, 9], matplotlib.colormaps["viridis"](1.0)[:3])


class Files(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = Path(self.dir.name)

    def tearDown(self):
        self.dir.cleanup()

    def test_reads_a_text_map(self):
        (self.path / "m.txt").write_text(text_map([2, 3], [(1, 0.5), (4, -1.0)]))
        self.assertEqual(plot_map.read_text_map(self.path / "m.txt"), ([2, 3], {1: 0.5, 4: -1.0}))

    def test_malformed_maps_are_named(self):
        (self.path / "a.txt").write_text("not a map\n")
        with self.assertRaisesRegex(plot_map.MapFileError, "a.txt: not an mlei text map"):
            plot_map.read_text_map(self.path / "a.txt")
        (self.path / "b.txt").write_text(text_map([2], [(1, 0.5)]).replace(" 0.5\n", "\n"))
        with self.assertRaisesRegex(plot_map.MapFileError, r"b.txt: line \d+: expected 4 values, found 3"):
            plot_map.read_text_map(self.path / "b.txt")

    def test_reads_a_cvt_map(self):
        (self.path / "c.txt").write_text(CVT_EXAMPLE)
        cvt, rewards = plot_map.read_text_map(self.path / "c.txt")
        np.testing.assert_array_equal(cvt.centroids, [[0.1, 0.2], [0.5, 0.5], [0.9, 0.7]])
        np.testing.assert_array_equal(cvt.lower, [0, 0])
        np.testing.assert_array_equal(cvt.upper, [1, 1])
        self.assertEqual(rewards, {0: 1.5, 2: -0.5})
        (self.path / "d.txt").write_text(cvt_map([[0.5, 0.5, 0.5]] * 4, [(3, 2.0)], lower=[0, -1, 0], upper=[1, 1, 5]))
        cvt, rewards = plot_map.read_text_map(self.path / "d.txt")
        self.assertEqual((cvt.centroids.shape, rewards), ((4, 3), {3: 2.0}))

    def test_malformed_cvt_maps_are_named(self):
        def refused(name, text, message):
            (self.path / name).write_text(text)
            with self.assertRaisesRegex(plot_map.MapFileError, name + ": " + message):
                plot_map.read_text_map(self.path / name)

        for k in ("0", "-1", "two", "1 2"):
            refused("k.txt", CVT_EXAMPLE.replace("centroids: 3", f"centroids: {k}"),
                    r"line 3: 'centroids:' must be an integer >= 1")
        refused("short.txt", CVT_EXAMPLE.replace("0.5 0.5\n", "0.5\n"),
                r"line 10: expected 2 values \(centroid 1\), found 1")
        refused("nan.txt", CVT_EXAMPLE.replace("0.5 0.5\n", "0.5 nan\n"), r"line 10: .*NaN or infinity")
        refused("word.txt", CVT_EXAMPLE.replace("0.5 0.5\n", "0.5 x\n"), r"line 10: .*not a number")
        refused("outside.txt", CVT_EXAMPLE.replace("0.9 0.7", "0.9 1.7"),
                r"line 11: centroid 2 is outside the descriptor range")
        refused("cell.txt", CVT_EXAMPLE.replace("2 0.88", "3 0.88"),
                r"line 14: cell '3' is not a centroid index \(0 to 2\)")
        refused("neg.txt", CVT_EXAMPLE.replace("2 0.88", "-1 0.88"), r"line 14: cell '-1' is not a centroid index")
        refused("width.txt", CVT_EXAMPLE.replace(" 0.1 0.2\n", " 0.1\n"), r"line 14: expected 6 values, found 5")
        refused("count.txt", CVT_EXAMPLE.replace("centroids: 3", "centroids: 2"),
                r"expected 2 centroid lines and 2 elite lines after the header, found 5")
        refused("range.txt", CVT_EXAMPLE.replace("upper: 1 1", "upper: 1 0"), r"line 5: each upper bound must exceed")
        refused("bins.txt", CVT_EXAMPLE.replace("centroids: 3", "bins: 3"), r"header line 'centroids:' is missing")

    def test_writes_cvt_png_and_svg(self):
        rng = np.random.default_rng(0)
        for dims in (2, 3):
            centroids = rng.random((200, dims)).round(6).tolist()
            elites = [(k, float(sum(centroids[k]))) for k in range(0, 200, 3)]
            (self.path / "c.txt").write_text(cvt_map(centroids, elites))
            for name, magic in (("c.png", b"\x89PNG\r\n\x1a\n"), ("c.svg", b"<?xml")):
                args = [str(self.path / "c.txt"), str(self.path / name), "--scale", "0", "2"]
                self.assertEqual(plot_map.main(args), 0)
                self.assertEqual((self.path / name).read_bytes()[:len(magic)], magic, f"{dims}-D {name}")
            if dims == 3:
                self.assertIn("projection on descriptor dimensions 0 and 1", (self.path / "c.svg").read_text())
        (self.path / "bad.txt").write_text(CVT_EXAMPLE.replace("centroids: 3", "centroids: 0"))
        self.assertEqual(plot_map.main([str(self.path / "bad.txt"), str(self.path / "x.png")]), 2)

    def test_writes_png_and_svg(self):
        (self.path / "m.txt").write_text(text_map([5] * 4, [(c, c / 7.0) for c in range(0, 625, 3)]))
        for name, magic in (("m.png", b"\x89PNG\r\n\x1a\n"), ("m.svg", b"<?xml")):
            self.assertEqual(plot_map.main([str(self.path / "m.txt"), str(self.path / name)]), 0)
            self.assertEqual((self.path / name).read_bytes()[:len(magic)], magic)
        self.assertEqual(plot_map.main([str(self.path / "missing.txt"), str(self.path / "x.png")]), 2)


if __name__ == "__main__":
    unittest.main()
