"""iglic.classify: grasps as arrays give the CLI's answers, element for element."""

import csv
import fractions
import json
import signal
import threading
import time
import unittest

import numpy as np

import iglic
from support import (assert_same_doubles, needs_binary, random_grasps_csv, read_csv_columns,
                     run_iglic, sample)

NUMBER_FIELDS = [key for key in iglic.CLASSIFY_FIELDS if key not in ("outcome", "outcome_code")]


class Shapes(unittest.TestCase):
    # The dict has every field of classify's CSV header but the name, and outcome_code
    # after outcome, in that order.
    def test_keys_follow_classify_fields(self):
        result = iglic.classify(np.pi, -np.pi / 4, -0.75, -0.5)
        self.assertEqual(tuple(result), iglic.CLASSIFY_FIELDS)
        self.assertEqual(iglic.CLASSIFY_FIELDS,
                         ("psi1", "psi2", "ratio", "tg_ratio", "outcome", "outcome_code", "n21",
                          "n23", "n24", "c2_star", "c1_star", "margin_angle", "margin_ratio"))

    # Scalars give 0-d arrays: numbers as float64, the outcome as str, its code as int8.
    def test_scalars_give_zero_dimensional_arrays(self):
        result = iglic.classify(np.pi, -np.pi / 4, -0.75, -0.5)
        for key, value in result.items():
            self.assertIsInstance(value, np.ndarray, key)
            self.assertEqual(value.shape, (), key)
        self.assertEqual(result["outcome"].dtype.kind, "U")
        self.assertEqual(result["outcome_code"].dtype, np.int8)
        for key in NUMBER_FIELDS:
            self.assertEqual(result[key].dtype, np.float64, key)
        self.assertEqual(str(result["outcome"]), "break4")

    # Inputs broadcast as numpy broadcasts, and each element is the scalar call's answer.
    def test_inputs_broadcast(self):
        psi1 = np.linspace(2.0, 4.0, 3)[:, None]
        psi2 = np.linspace(-1.2, 1.2, 4)
        result = iglic.classify(psi1, psi2, [0.5, -0.5, 0.0, 1.5], -0.4)
        for key in iglic.CLASSIFY_FIELDS:
            self.assertEqual(result[key].shape, (3, 4), key)
        for i in range(3):
            for j in range(4):
                one = iglic.classify(psi1[i, 0], psi2[j], [0.5, -0.5, 0.0, 1.5][j], -0.4)
                for key in iglic.CLASSIFY_FIELDS:
                    self.assertTrue(np.array_equal(result[key][i, j], one[key], equal_nan=True)
                                    if key in NUMBER_FIELDS else result[key][i, j] == one[key],
                                    f"{key} at {i}, {j}")

    # Lists, integers, non-contiguous arrays and float32 read as the same doubles would.
    def test_array_likes_read_as_doubles(self):
        psi2 = np.linspace(-1, 1, 10)
        expected = iglic.classify(3.0, psi2[::2].copy(), 0.5)
        got = iglic.classify(3, list(psi2[::2]), 0.5)
        strided = iglic.classify(np.float64(3), psi2[::2], np.array([0.5]))
        for key in NUMBER_FIELDS:
            np.testing.assert_array_equal(got[key], expected[key])
            np.testing.assert_array_equal(strided[key], expected[key])

    # An empty array is classified as no grasps.
    def test_empty_arrays(self):
        result = iglic.classify(np.zeros(0), 0.0, 0.5)
        self.assertEqual(result["outcome"].shape, (0,))
        self.assertEqual(result["n21"].shape, (0,))


class Values(unittest.TestCase):
    # Angles count modulo 2 pi and come back reduced, psi1 to [0, 2pi), psi2 to (-pi, pi].
    def test_angles_come_back_reduced(self):
        result = iglic.classify(np.pi + 2 * np.pi, -np.pi / 4 - 2 * np.pi, -0.75)
        self.assertTrue(0 <= result["psi1"] < 2 * np.pi)
        self.assertTrue(-np.pi < result["psi2"] <= np.pi)
        self.assertAlmostEqual(float(result["psi2"]), -np.pi / 4, places=12)

    # A scalar angle may be the CLI's text: "pi", "-pi/4", "7pi/6", "-45deg".
    def test_angle_text_reads_as_the_cli_reads_it(self):
        from_text = iglic.classify("7pi/6", "-45deg", "0.7", "-0.5")
        from_numbers = iglic.classify(7 * np.pi / 6, -np.pi / 4, 0.7, -0.5)
        for key in NUMBER_FIELDS:
            self.assertEqual(float(from_text[key]), float(from_numbers[key]), key)

    # Where cos psi1 is zero, n21 and n24 are unknown: NaN; without tg_ratio, so are the
    # liftoff forces; outside the chart (slide), they are too.
    def test_unknown_values_are_nan(self):
        vertical = iglic.classify(np.pi / 2, 0.0, 0.5, -0.5)
        self.assertTrue(np.isnan(vertical["n21"]) and np.isnan(vertical["n24"]))
        self.assertFalse(np.isnan(vertical["n23"]))
        unknown_weight = iglic.classify(np.pi, -np.pi / 4, -0.75)
        self.assertEqual(str(unknown_weight["outcome"]), "break4")
        self.assertTrue(np.isnan(unknown_weight["tg_ratio"]))
        self.assertTrue(np.isnan(unknown_weight["c2_star"]) and np.isnan(unknown_weight["c1_star"]))
        slide = iglic.classify(0.0, 0.0, 0.5, -0.5)
        self.assertEqual(str(slide["outcome"]), "slide")
        self.assertTrue(np.isnan(slide["c2_star"]))

    # A masked tg_ratio, or None in a list of them, is unknown for that grasp only.
    def test_masked_or_none_tg_ratio_is_unknown(self):
        known = iglic.classify(np.pi, -np.pi / 4, -0.75, -0.5)
        unknown = iglic.classify(np.pi, -np.pi / 4, -0.75)
        for tg_ratio in (np.ma.masked_array([-0.5, np.nan], [False, True]), [-0.5, None]):
            result = iglic.classify(np.pi, -np.pi / 4, -0.75, tg_ratio)
            self.assertEqual(float(result["c2_star"][0]), float(known["c2_star"]))
            self.assertTrue(np.isnan(result["c2_star"][1]))
            self.assertTrue(np.isnan(result["tg_ratio"][1]))
            self.assertEqual(result["outcome"][1], str(unknown["outcome"]))

    # outcome_code indexes OUTCOMES, which lists the outcomes in the core's order, and
    # outcome is its name; every outcome occurs on a grid across the chart.
    def test_outcome_code_indexes_outcomes(self):
        self.assertEqual(iglic.OUTCOMES,
                         ("slide", "jam", "break3", "break4", "break34", "break3or4"))
        psi1 = np.linspace(0, 2 * np.pi, 61)[:, None, None]
        psi2 = np.linspace(-np.pi, np.pi, 61)[None, :, None]
        ratio = np.array([-1.0, 0.0, 0.5, 1.0])
        for tg_ratio in (None, -0.5):
            result = iglic.classify(psi1, psi2, ratio, tg_ratio)
            names = np.array(iglic.OUTCOMES)[result["outcome_code"]]
            np.testing.assert_array_equal(names, result["outcome"])
        both = iglic.classify(5 * np.pi / 6, 0, 0.5, -0.8660254037844386)
        self.assertEqual(str(both["outcome"]), "break34")
        seen = set(iglic.classify(psi1, psi2, ratio, -0.5)["outcome"].ravel()) | set(
            iglic.classify(psi1, psi2, ratio)["outcome"].ravel()) | {"break34"}
        self.assertEqual(seen, set(iglic.OUTCOMES))

    # Large inputs are split across threads; the answers are those of the same grasps
    # classified a few at a time, on one thread.
    def test_threads_give_the_answers_of_one_thread(self):
        rng = np.random.default_rng(7)
        count = 300_001
        psi1, psi2 = rng.uniform(-7, 7, count), rng.uniform(-7, 7, count)
        ratio, tg_ratio = rng.uniform(-2, 2, count), rng.uniform(-0.99, -0.01, count)
        whole = iglic.classify(psi1, psi2, ratio, tg_ratio)
        for start in range(0, count, 60_000):
            part = slice(start, start + 1000)
            piece = iglic.classify(psi1[part], psi2[part], ratio[part], tg_ratio[part])
            for key in iglic.CLASSIFY_FIELDS:
                np.testing.assert_array_equal(whole[key][part], piece[key], err_msg=key)


class Refusals(unittest.TestCase):
    def message(self, *args):
        with self.assertRaises(ValueError) as raised:
            iglic.classify(*args)
        return str(raised.exception)

    # NaN and infinity are refused, naming the input and the element's index in it.
    def test_nan_and_infinity_name_the_element(self):
        self.assertEqual(self.message([1.0, np.nan], 0.0, 0.5),
                         "psi1[1]: nan must be a finite number")
        self.assertEqual(self.message(3.0, 0.0, np.inf), "ratio: inf must be a finite number")
        self.assertEqual(self.message(3.0, np.zeros((4, 1)), [[0, 1, -np.inf]]),
                         "ratio[0, 2]: -inf must be a finite number")

    # tg_ratio must lie strictly inside (-1, 0), with the core's sentence.
    def test_tg_ratio_outside_the_interval(self):
        tg_ratio = np.full((2, 3), -0.5)
        tg_ratio[1, 2] = -1.5
        self.assertEqual(
            self.message(3.0, 0.0, 0.5, tg_ratio),
            "tg_ratio[1, 2]: -1.5 must lie strictly between -1 and 0 (the weight's line of "
            "action must pass between the support contacts, inequality (7))")
        self.assertTrue(self.message(3.0, 0.0, 0.5, 0.0).startswith("tg_ratio: 0 must lie"))

    # Of several refused grasps, the first in C order is named, also across threads.
    def test_the_first_refused_grasp_is_named(self):
        psi1 = np.full(200_000, 3.0)
        psi1[[150_000, 190_000]] = np.nan
        psi2 = np.zeros(200_000)
        psi2[160_000] = np.inf
        self.assertEqual(self.message(psi1, psi2, 0.5), "psi1[150000]: nan must be a finite number")

    # Shapes that do not broadcast are refused with all the shapes.
    def test_shapes_that_do_not_broadcast(self):
        self.assertEqual(self.message([1, 2, 3], [1, 2], 0.5),
                         "psi1, psi2 and ratio do not broadcast together: shapes (3,), (2,) and ()")
        self.assertEqual(
            self.message(np.zeros((2, 3)), 0.0, 0.5, np.zeros(2) - 0.5),
            "psi1, psi2, ratio and tg_ratio do not broadcast together: shapes (2, 3), (), () and (2,)")

    # Text that is not an angle or a number is refused as the CLI refuses it.
    def test_text_that_is_not_a_number(self):
        self.assertEqual(self.message("abc", 0.0, 0.5),
                         'psi1: "abc" is not an angle (write radians as -0.785, degrees as '
                         '-45deg, or a multiple of pi as -pi/4)')
        self.assertTrue(self.message(3.0, 0.0, "pi").startswith('ratio: "pi" is not a number'))
        # Text in a list or array is read element by element, and the element is named.
        self.assertEqual(self.message(["pi", "x"], 0.0, 0.5),
                         'psi1[1]: "x" is not an angle (write radians as -0.785, degrees as '
                         '-45deg, or a multiple of pi as -pi/4)')
        self.assertTrue(self.message(3.0, 0.0, np.array([["0.5", "y"]])).startswith(
            'ratio[0, 1]: "y" is not a number'))

    # Only tg_ratio may be unknown: a masked element or None in the other inputs is
    # refused, named by its index, never read as the value hidden under the mask.
    def test_only_tg_ratio_may_be_unknown(self):
        self.assertEqual(self.message(np.ma.masked_array([3.1], [True]), 0.2, 0.5),
                         "psi1[0]: masked: only tg_ratio may be unknown")
        self.assertEqual(self.message(3.0, np.ma.masked_array([[0.1, 0.2]], [[False, True]]), 0.5),
                         "psi2[0, 1]: masked: only tg_ratio may be unknown")
        self.assertEqual(self.message(3.0, 0.2, [0.5, None]),
                         "ratio[1]: None: only tg_ratio may be unknown")
        self.assertEqual(self.message(None, 0.0, 0.5),
                         "psi1: None is not an angle: only tg_ratio may be unknown")
        self.assertEqual(self.message(3.0, 0.0, None),
                         "ratio: None is not a number: only tg_ratio may be unknown")
        # A mask that hides nothing is no refusal.
        unmasked = iglic.classify(np.ma.masked_array([3.1], [False]), 0.2, 0.5)
        self.assertEqual(unmasked["outcome"].tolist(), iglic.classify([3.1], 0.2, 0.5)["outcome"].tolist())

    # Values that are not real numbers are refused with the input's name and dtype, not
    # cast: complex (whose imaginary part a cast drops), dates and durations, records,
    # raw bytes.
    def test_values_that_are_not_real_numbers(self):
        refused = {
            "complex128": np.array([3 + 1j]),
            "datetime64[D]": np.array(["2020-01-01"], dtype="datetime64[D]"),
            "timedelta64[s]": np.array([3], dtype="timedelta64[s]"),
            "[('a', '<f8')]": np.zeros(2, dtype=[("a", "f8")]),
            "|V2": np.void(b"ab"),
            "|S2": b"pi",
        }
        for dtype, value in refused.items():
            self.assertEqual(self.message(value, 0.0, 0.5),
                             f"psi1: dtype {dtype} does not hold real numbers (give bool, "
                             "integer or floating-point numbers, or an angle's or number's text)")
        self.assertTrue(self.message(3.0, 1j, 0.5).startswith("psi2: dtype complex128 does not"))
        self.assertEqual(self.message([3.0, 1j], 0.0, 0.5)[:33], "psi1: dtype complex128 does not h")
        self.assertEqual(self.message(3.0, 0.0, [0.5, 2j, "1"]), "ratio[1]: 2j (complex) is not a number")
        self.assertEqual(self.message(3.0, 0.0, 0.5, [-0.5, np.datetime64("2020-01-01")]),
                         "tg_ratio[1]: numpy.datetime64('2020-01-01') (datetime64) is not a number")

    # A Python integer too large for a double is refused as the CLI refuses such text.
    def test_integers_out_of_range(self):
        self.assertEqual(self.message(10**400, 0.0, 0.5),
                         "psi1: an integer of 401 digits is out of the range of a finite double")

    # bool, integer and floating dtypes, and object arrays or lists of numbers and text,
    # read as the same doubles would.
    def test_real_number_types_are_read(self):
        expected = iglic.classify([3.0, 1.0, 0.0, np.pi], 0.25, 0.5, -0.5)
        for psi1 in ([3, True, False, "pi"], np.array([3, 1, 0, np.pi], dtype=object),
                     np.array(["3", "1", "0", "pi"]),
                     [np.uint8(3), np.bool_(True), fractions.Fraction(0), np.float64(np.pi)]):
            got = iglic.classify(psi1, 0.25, 0.5, -0.5)
            for key in NUMBER_FIELDS:
                assert_same_doubles(self, got[key], expected[key], f"{key} of {psi1!r}")
        self.assertEqual(str(iglic.classify(np.array("pi"), 0, 0.5)["outcome"]),
                         str(iglic.classify("pi", 0, 0.5)["outcome"]))

    # The sentences after the place are the CLI's, word for word.
    @needs_binary
    def test_sentences_are_the_clis(self):
        for args, cli_args, flag in (
            ((3.0, 0.0, 0.5, -1.5), ["--tg-ratio", "-1.5"], "--tg-ratio"),
            (("7pi/x", 0.0, 0.5), ["--psi1", "7pi/x"], "--psi1"),
            ((3.0, 0.0, "1e999"), ["--ratio", "1e999"], "--ratio"),
        ):
            given = dict(zip(["--psi1", "--psi2", "--ratio"], ["3", "0", "0.5"]))
            given.update(dict(zip(cli_args[::2], cli_args[1::2])))
            status, _, stderr = run_iglic("classify", *[x for kv in given.items() for x in kv],
                                          check=False)
            self.assertEqual(status, 2)
            cli_sentence = stderr.strip().removeprefix("iglic: " + flag + ": ")
            ours = self.message(*args)
            self.assertEqual(ours.split(": ", 1)[1], cli_sentence)


class Interrupts(unittest.TestCase):
    # Ctrl-C stops a long call: SIGINT, sent while the grasps are classified, raises
    # KeyboardInterrupt out of classify long before the whole run would have ended.
    def test_sigint_stops_a_long_call(self):
        psi1 = np.full(6_000_000, 3.0)
        # The whole run's time, the second of two: the first also pays for the memory's
        # first use, which a later call reuses.
        for _ in range(2):
            started = time.perf_counter()
            iglic.classify(psi1, 0.2, 0.5, -0.5)
            whole_run = time.perf_counter() - started
        main = threading.main_thread().ident
        timer = threading.Timer(0.05, signal.pthread_kill, (main, signal.SIGINT))
        started = time.perf_counter()
        timer.start()
        try:
            with self.assertRaises(KeyboardInterrupt):
                iglic.classify(psi1, 0.2, 0.5, -0.5)
            interrupted_after = time.perf_counter() - started
        finally:
            timer.join()
        # A call answered every 64 Ki grasps stops within milliseconds of the signal; a
        # call that finishes first takes the whole run.
        self.assertLess(interrupted_after, 0.05 + whole_run / 2,
                        f"interrupted after {interrupted_after:.3f} s of a {whole_run:.3f} s run")


@needs_binary
class SameAsTheCli(unittest.TestCase):
    # Each grasp of the samples, angles written as text, gives the CLI's row.
    def test_samples(self):
        for name in ("paper-grasps.csv", "paper-grasps.json", "paper-grasps.jsonl", "fig7.json"):
            _, out, _ = run_iglic("classify", "--input", sample(name), "--format", "csv")
            cli = read_csv_columns(out)
            if name.endswith(".csv"):
                with open(sample(name), newline="") as file:
                    grasps = list(csv.DictReader(file))
            elif name.endswith(".jsonl"):
                with open(sample(name)) as file:
                    grasps = [json.loads(line) for line in file if line.strip()]
            else:
                with open(sample(name)) as file:
                    grasps = json.load(file)["grasps"]
            self.assertEqual(len(grasps), len(cli["outcome"]), name)
            for row, grasp in enumerate(grasps):
                tg_ratio = grasp.get("tg_ratio")
                result = iglic.classify(grasp["psi1"], grasp["psi2"], grasp["ratio"],
                                        tg_ratio if tg_ratio not in ("", None) else None)
                self.assertEqual(str(result["outcome"]), cli["outcome"][row], f"{name} row {row}")
                for key in NUMBER_FIELDS:
                    assert_same_doubles(self, result[key], cli[key][row], f"{name} row {row} {key}")

    # 100,000 random grasps (scripts/random-grasps.sh) as arrays give the CLI's output,
    # every number bit for bit.
    def test_random_grasps(self):
        grasps_csv = random_grasps_csv(100_000)
        _, out, _ = run_iglic("classify", "--input", "-", "--input-format", "csv", "--format",
                              "csv", input=grasps_csv)
        cli = read_csv_columns(out)
        inputs = read_csv_columns(grasps_csv)
        result = iglic.classify(inputs["psi1"], inputs["psi2"], inputs["ratio"], inputs["tg_ratio"])
        self.assertEqual(result["outcome"].shape, (100_000,))
        np.testing.assert_array_equal(result["outcome"], np.array(cli["outcome"]))
        for key in NUMBER_FIELDS:
            assert_same_doubles(self, result[key], cli[key], key)
        # The sample is no fluke of one region: every outcome but the measure-zero break34.
        self.assertEqual(set(cli["outcome"]), set(iglic.OUTCOMES) - {"break34", "break3or4"})

    # Without tg_ratio, the same grasps give the CLI's break3or4 and unknown forces.
    def test_random_grasps_without_tg_ratio(self):
        grasps_csv = random_grasps_csv(20_000)
        inputs = read_csv_columns(grasps_csv)
        without = "\n".join(",".join(line.split(",")[:3])
                            for line in grasps_csv.decode().splitlines()) + "\n"
        _, out, _ = run_iglic("classify", "--input", "-", "--input-format", "csv", "--format",
                              "csv", input=without.encode())
        cli = read_csv_columns(out)
        result = iglic.classify(inputs["psi1"], inputs["psi2"], inputs["ratio"])
        np.testing.assert_array_equal(result["outcome"], np.array(cli["outcome"]))
        self.assertIn("break3or4", cli["outcome"])
        for key in NUMBER_FIELDS:
            assert_same_doubles(self, result[key], cli[key], key)


if __name__ == "__main__":
    unittest.main()
