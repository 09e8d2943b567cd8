"""analyzers.compare end to end: tests/workflows/valid/compare-smoothers.yaml (uniform against cotangent
weights on a small synthetic basin) run by the basinmesh command, its page and JSON twin read back and
checked against the variants' own reports (writers.quality), recomputed here."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from html.parser import HTMLParser
from pathlib import Path

BIN = os.environ["BASINMESH_BIN"]
SOURCE = Path(os.environ["BASINMESH_SOURCE_DIR"])
MODEL_A2 = Path(os.environ.get("BASINMESH_SHARED_DIR", SOURCE.parent / "shared")) / "data" / "ringmesh" / "modelA2.ml"
WORKFLOW = SOURCE / "tests" / "workflows" / "valid" / "compare-smoothers.yaml"
VARIANTS = ["quality_uniform", "quality_cotangent"]
HIGHER = ("orthogonality", "scaled_jacobian", "hex_fraction")
LOWER = ("column_tilt", "xy_angle_deviation", "face_non_orthogonality", "tpfa_flux_error", "inverted_cells",
         "node_to_horizon_distance", "cells_with_scaled_jacobian_below")
VOID = {"meta", "br", "img", "input", "link", "hr", "col", "area", "base", "wbr", "source", "track", "embed"}


class TagBalance(HTMLParser):
    """Every element closed in order; SVG series and figures counted."""

    def __init__(self):
        super().__init__()
        self.stack, self.errors, self.series, self.svgs = [], [], [], 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "svg":
            self.svgs += 1
            self.series.append([])
        if tag == "path" and a.get("class") == "series":
            self.series[-1].append(a["data-variant"])
        if tag not in VOID:
            self.stack.append(tag)

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if tag not in VOID:
            self.stack.pop()

    def handle_endtag(self, tag):
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"</{tag}> closes {self.stack[-1:]}")
        else:
            self.stack.pop()


def direction(name):
    if name.startswith(HIGHER):
        return 1
    if name.startswith(LOWER):
        return -1
    return 0


class CompareWorkflow(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="basinmesh-compare-"))
        # The workflow as shipped, plus a writers.quality per variant for an independent look at each report.
        text = WORKFLOW.read_text()
        for v in VARIANTS:
            text += f"  write_{v}: {{ type: writers.quality, in: {{ report: {v}.report }}, params: {{ path: {v}.json }} }}\n"
        cls.workflow = cls.tmp / "compare.yaml"
        cls.workflow.write_text(text)
        cls.page = cls.tmp / "page" / "compare.html"
        cls.page.parent.mkdir()
        cls.result = cls.run_workflow(cls.page)
        cls.reports = {v: json.loads((cls.tmp / f"{v}.json").read_text()) for v in VARIANTS}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    @classmethod
    def run_workflow(cls, page, *extra, workflow=None):
        return subprocess.run(
            [BIN, "run", str(workflow or cls.workflow), "--set", f"compare.path={page}", *extra],
            capture_output=True, text=True, timeout=600)

    def setUp(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        self.json = json.loads(self.page.with_suffix(".json").read_text())

    def test_both_files_and_nothing_else_are_written(self):
        self.assertEqual(sorted(p.name for p in self.page.parent.iterdir()), ["compare.html", "compare.json"])

    def test_labels_come_from_the_producers(self):
        self.assertEqual(self.json["variants"], VARIANTS)
        self.assertEqual(self.json["baseline"], VARIANTS[0])
        log = self.result.stdout + self.result.stderr
        self.assertIn(f"compare: {VARIANTS[0]} (baseline): best in {self.json['wins'][VARIANTS[0]]} of", log)
        self.assertIn(f"compare: {VARIANTS[1]}: best in {self.json['wins'][VARIANTS[1]]} of", log)

    def test_statistics_match_each_variants_own_report(self):
        names = [m["name"] for m in self.reports[VARIANTS[0]]["metrics"]]
        self.assertEqual([m["name"] for m in self.json["metrics"]], names)  # the first report's order
        for m in self.json["metrics"]:
            for v in VARIANTS:
                own = next(r for r in self.reports[v]["metrics"] if r["name"] == m["name"])
                for stat in ("count", "min", "p1", "p5", "median", "p95", "mean", "max"):
                    self.assertEqual(m["statistics"][stat]["values"][v], own[stat], (m["name"], v, stat))
                p95 = m["statistics"]["p95"]["values"][v]
                self.assertTrue(own["median"] <= p95 <= own["max"], (m["name"], v, p95))

    def test_best_marks_follow_each_metrics_direction(self):
        rows = [(m["name"], s, r) for m in self.json["metrics"] for s, r in m["statistics"].items() if s != "count"]
        rows += [(s["name"], "value", s["row"]) for s in self.json["scalars"]]
        marked = 0
        for name, stat, row in rows:
            sign, values = direction(name), row["values"]
            if sign == 0 or len(set(values.values())) == 1:
                self.assertEqual(row["best"], [], (name, stat))
                continue
            best = max(sign * x for x in values.values())
            tied = [v for v in VARIANTS if abs(sign * values[v] - best) <= 1e-12 * max(1, abs(best))]
            # Every variant within the tolerance of the best: a tie, nobody marked.
            self.assertEqual(row["best"], [] if len(tied) == len(VARIANTS) else tied, (name, stat, values))
            marked += len(tied) < len(VARIANTS)
        self.assertGreater(marked, 10)
        self.assertEqual(sum(self.json["wins"].values()), sum(len(r["best"]) for _, _, r in rows))

    def test_deltas_pair_every_element(self):
        paired = 0
        for m in self.json["metrics"]:
            (d,) = m["deltas"]
            self.assertEqual(d["variant"], VARIANTS[1])
            if d["paired"]:
                paired += 1
                self.assertEqual(d["improved"] + d["worsened"] + d["unchanged"],
                                 m["statistics"]["count"]["values"][VARIANTS[0]])
                self.assertGreaterEqual(d["largest_loss"], d["mean_loss"])
            else:
                self.assertIn("not paired", d["reason"])
        self.assertGreaterEqual(paired, 3)  # same topology: the grid metrics at least
        ortho = next(m for m in self.json["metrics"] if m["name"] == "orthogonality")["deltas"][0]
        self.assertGreater(ortho["improved"] + ortho["worsened"], 0, "the two weights gave the same grid")

    def test_page_is_self_contained_html_with_a_series_per_variant(self):
        html = self.page.read_text()
        self.assertTrue(html.startswith("<!DOCTYPE html>\n<html lang=\"en\">"))
        for external in ("<link", "<script", "src=", "href=", "@import", "url("):
            self.assertNotIn(external, html)
        parser = TagBalance()
        parser.feed(html)
        parser.close()
        self.assertEqual(parser.errors, [])
        self.assertEqual(parser.stack, [])
        wanted = [m["name"] for m in self.json["metrics"] if m["name"].startswith(
            ("orthogonality", "scaled_jacobian", "column_tilt", "face_non_orthogonality", "tpfa_flux_error"))]
        self.assertEqual(parser.svgs, len(wanted))
        for name in ("column_tilt", "face_non_orthogonality", "tpfa_flux_error"):  # the flow-readiness pair too
            self.assertIn(name, wanted)
        for series in parser.series:
            self.assertEqual(series, VARIANTS)

    def test_same_bytes_twice_and_labels_and_baseline_from_parameters(self):
        again = self.tmp / "again.html"
        r = self.run_workflow(again, "--set", "compare.labels=[u,c]", "--set", "compare.baseline=c")
        self.assertEqual(r.returncode, 0, r.stderr)
        j = json.loads(again.with_suffix(".json").read_text())
        self.assertEqual((j["variants"], j["baseline"]), (["u", "c"], "c"))
        same = self.tmp / "same.html"
        self.assertEqual(self.run_workflow(same).returncode, 0)
        self.assertEqual(same.read_bytes(), self.page.read_bytes())
        self.assertEqual(same.with_suffix(".json").read_bytes(), self.page.with_suffix(".json").read_bytes())

    def test_one_report_is_refused(self):
        text = self.workflow.read_text().replace(
            "reports: [quality_uniform.report, quality_cotangent.report]", "reports: [quality_uniform.report]")
        single = self.tmp / "single.yaml"
        single.write_text(text)
        out = self.tmp / "single.html"
        r = self.run_workflow(out, workflow=single)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("two or more reports", r.stderr + r.stdout)
        self.assertFalse(out.exists())


class ShippedWorkflowOnModelA2(unittest.TestCase):
    """Runs a workflow of workflows/ as shipped on modelA2 (--set read.path) in a temporary working folder."""

    def run_shipped(self, name, work):
        """The folder the workflow wrote (<work>/<name>); skips the test without modelA2."""
        if not MODEL_A2.exists():
            self.skipTest("../shared/data/ringmesh/modelA2.ml is not beside the checkout")
        r = subprocess.run([BIN, "run", str(SOURCE / "workflows" / f"{name}.yaml"), "--set", f"read.path={MODEL_A2}"],
                           cwd=work, capture_output=True, text=True, timeout=900)
        self.assertEqual(r.returncode, 0, r.stderr)
        return Path(work) / name


class AbSmoothing(ShippedWorkflowOnModelA2):
    """workflows/ab-smoothing.yaml as shipped, on modelA2 (--set read.path): one branch per weighting made by its `vary:`,
    gathered by analyzers.compare, everything written under the working folder."""

    def test_three_weightings_compared_on_modelA2(self):
        with tempfile.TemporaryDirectory(prefix="basinmesh-ab-") as work:
            out = self.run_shipped("ab-smoothing", work)
            weights = ["uniform", "cotangent", "mean_value"]
            self.assertEqual(sorted(p.name for p in out.iterdir() if p.suffix != ".vtp"),
                             sorted(["report.html", "report.json"] + [f"mesh.{w}.vtu" for w in weights]))
            j = json.loads((out / "report.json").read_text())
            self.assertEqual(j["variants"], weights)
            scalars = {s["name"]: s["row"]["values"] for s in j["scalars"]}
            for w in weights:
                self.assertEqual(scalars["inverted_cells"][w], 0, w)
                self.assertAlmostEqual(scalars["volume"][w] / 7.7623e11, 1, delta=1e-3)
            metrics = {m["name"]: m for m in j["metrics"]}
            # Every node and split copy lies on its own horizon within 1e-6 of the model's size (16 km).
            for w in weights:
                self.assertLess(metrics["node_to_horizon_distance"]["statistics"]["max"]["values"][w], 0.016, w)
                self.assertLessEqual(scalars["cells_with_scaled_jacobian_below_0.2"][w],
                                     scalars["cells_with_scaled_jacobian_below_0.3"][w])
            # The same grid topology in every branch: every grid quad is paired with its twin.
            for d in metrics["orthogonality"]["deltas"]:
                self.assertTrue(d["paired"], d)
                self.assertGreater(d["improved"] + d["worsened"], 0, d)


class AbUnfolding(ShippedWorkflowOnModelA2):
    """workflows/ab-unfolding.yaml as shipped, on modelA2 (--set read.path) with the paper's placement: the mean-value
    flattening against the plan projection. The projection puts a grid node at one plan position on
    every horizon: its columns lean less (mean and 95th percentile). The flattening keeps the dipping
    horizons' own shape: its quads are nearer right angles in 3D (5th percentile and mean). Both
    meshes valid and conforming by the independent checker, with the box's volume."""

    def test_harmonic_against_projection_on_modelA2(self):
        sys.path.insert(0, str(SOURCE / "tests" / "mesher"))
        import mesh_checker
        with tempfile.TemporaryDirectory(prefix="basinmesh-ab-") as work:
            out = self.run_shipped("ab-unfolding", work)
            for name in ("harmonic", "projection"):
                report = mesh_checker.check(str(out / f"{name}.vtu"), expect_volume=7.76228600459e11, volume_rtol=1e-6)
                self.assertTrue(report["ok"], (name, report["violations"]))
            j = json.loads((out / "report.json").read_text())
            self.assertEqual(j["variants"], ["harmonic_quality", "projection_quality"])
            metrics = {m["name"]: m["statistics"] for m in j["metrics"]}
            tilt, orthogonality = metrics["column_tilt"], metrics["orthogonality"]
            for q in ("mean", "p95"):
                self.assertEqual(tilt[q]["best"], ["projection_quality"], q)
                self.assertLess(tilt[q]["values"]["projection_quality"], 0.7 * tilt[q]["values"]["harmonic_quality"])
            for q in ("p5", "mean"):
                self.assertEqual(orthogonality[q]["best"], ["harmonic_quality"], q)


if __name__ == "__main__":
    unittest.main()
