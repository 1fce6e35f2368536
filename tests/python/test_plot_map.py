"""python/plot_map.py: the nested layout, the colours, the text-map reader and the files it writes."""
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
        # GridShape: the last dimension varies fastest.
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

    def test_writes_png_and_svg(self):
        (self.path / "m.txt").write_text(text_map([5] * 4, [(c, c / 7.0) for c in range(0, 625, 3)]))
        for name, magic in (("m.png", b"\x89PNG\r\n\x1a\n"), ("m.svg", b"<?xml")):
            self.assertEqual(plot_map.main([str(self.path / "m.txt"), str(self.path / name)]), 0)
            self.assertEqual((self.path / name).read_bytes()[:len(magic)], magic)
        self.assertEqual(plot_map.main([str(self.path / "missing.txt"), str(self.path / "x.png")]), 2)


if __name__ == "__main__":
    unittest.main()
