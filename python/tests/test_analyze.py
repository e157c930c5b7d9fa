"""iglic.analyze: objects give the records and messages of `iglic analyze`."""

import json
import os
import tempfile
import unittest
import warnings

import numpy as np

import iglic
from support import needs_binary, run_iglic, sample

BLOCK = {"name": "block", "polygon": [[0, 0], [3, 0], [3, 2], [0, 2]], "cg": [1.5, 1.0],
         "fingers": [{"edge": 1, "at": 0.25, "name": "thumb"}, {"point": [0, 0.5]}]}
BOWTIE = {"name": "bowtie", "polygon": [[0, 0], [2, 2], [2, 0], [0, 2]],
          "fingers": [{"edge": 0, "at": 0.5}, {"edge": 2, "at": 0.5}]}


def document_text(objects):
    """The JSON document analyze reads dicts from, as docs/python.md describes it: one
    object a line, named `objects` in messages."""
    return '{"objects": [' + ",\n".join(json.dumps(o) for o in objects) + "]}"


def cli_records(path, *args):
    _, out, _ = run_iglic("analyze", path, "--format", "jsonl", *args)
    return [json.loads(line) for line in out.decode().splitlines()]


class Records(unittest.TestCase):
    # A dict gives one record, keyed by analyze's fields in their order; a list, a list.
    def test_one_object_or_a_list(self):
        record = iglic.analyze(BLOCK)
        self.assertIsInstance(record, dict)
        self.assertEqual(tuple(record), iglic.ANALYSIS_FIELDS)
        self.assertEqual(record["name"], "block")
        self.assertEqual(record["outcome"], "jam")
        records = iglic.analyze([BLOCK, dict(BLOCK, name="again")])
        self.assertEqual([r["name"] for r in records], ["block", "again"])
        self.assertEqual(iglic.analyze([]), [])
        # A whole document, as json.load reads a file of several, gives a list as well.
        self.assertEqual(iglic.analyze({"objects": [BLOCK, BLOCK]}), [record, record])

    # numpy arrays and numpy numbers serve as an object's values.
    def test_numpy_values(self):
        with_numpy = dict(BLOCK, polygon=np.array(BLOCK["polygon"], dtype=float),
                          cg=np.array([1.5, 1.0]),
                          fingers=[{"edge": np.int64(1), "at": np.float64(0.25), "name": "thumb"},
                                   {"point": np.array([0.0, 0.5])}])
        self.assertEqual(iglic.analyze(with_numpy), iglic.analyze(BLOCK))

    # The classify fields of a two-finger object are classify's answer for its grasp.
    def test_the_grasp_is_classified_as_classify_does(self):
        record = iglic.analyze(BLOCK)
        result = iglic.classify(record["psi1"], record["psi2"], record["ratio"], record["tg_ratio"])
        self.assertEqual(str(result["outcome"]), record["outcome"])
        for key in ("n21", "n23", "n24", "c2_star", "c1_star", "margin_angle", "margin_ratio"):
            value = np.nan if record[key] is None else record[key]
            np.testing.assert_array_equal(result[key], value, err_msg=key)


class Refusals(unittest.TestCase):
    # A bad object raises ValueError, named by its place in the document made of the dicts.
    def test_a_bad_object_names_its_place(self):
        with self.assertRaises(ValueError) as raised:
            iglic.analyze([BLOCK, BOWTIE])
        self.assertRegex(str(raised.exception), r"^objects:2:2: \$\.objects\[1\] \(bowtie\): edges 0 and 2 cross$")

    # With keep_going, a bad object gets a record with outcome "error" and its message.
    def test_keep_going_gives_error_records(self):
        records = iglic.analyze([BOWTIE, BLOCK], keep_going=True)
        self.assertEqual([r["outcome"] for r in records], ["error", "jam"])
        self.assertEqual(records[0]["name"], "bowtie")
        self.assertRegex(records[0]["error"], r"^objects:1:15: \$\.objects\[0\] \(bowtie\): edges 0 and 2 cross$")

    # NaN and infinity, which JSON cannot hold, are refused by their JSON path in the
    # document the dicts make, with the io layer's words, before anything is read.
    def test_non_finite_numbers_name_their_path(self):
        for objects, message in (
            (dict(BLOCK, cg=[float("nan"), 1]), "$.cg[0]: nan must be a finite number"),
            ([BLOCK, dict(BLOCK, cg=np.array([1.0, np.inf]))],
             "$.objects[1].cg[1]: inf must be a finite number"),
            ({"objects": [dict(BLOCK, polygon=[[0, 0], [3, -np.inf], [3, 2]])]},
             "$.objects[0].polygon[1][1]: -inf must be a finite number"),
            (dict(BLOCK, fingers=[{"edge": 1, "at": np.float32("nan")}, {"point": [0, 0.5]}]),
             "$.fingers[0].at: nan must be a finite number"),
        ):
            with self.assertRaises(ValueError) as raised:
                iglic.analyze(objects, keep_going=True)
            self.assertEqual(str(raised.exception), message)

    # What is neither objects nor a path is refused with a TypeError that says what is
    # taken; a path may be bytes, as os.listdir gives names.
    def test_objects_or_a_path(self):
        with self.assertRaises(TypeError) as raised:
            iglic.analyze(None)
        self.assertEqual(str(raised.exception), "objects: NoneType is not an object (a dict), "
                         "a sequence of them, or a file's path")
        self.assertEqual(iglic.analyze(os.fsencode(sample("objects.json"))),
                         iglic.analyze(sample("objects.json")))

    # Error records (keep_going) have the key `error` after ANALYSIS_FIELDS, as the CLI's
    # JSON Lines records of a bad object do; other records have exactly ANALYSIS_FIELDS.
    def test_error_records_add_the_key_error(self):
        bad, good = iglic.analyze([BOWTIE, BLOCK], keep_going=True)
        self.assertEqual(tuple(good), iglic.ANALYSIS_FIELDS)
        self.assertEqual(tuple(bad), iglic.ANALYSIS_FIELDS + ("error",))

    # The margin is checked as the CLI's --vertex-margin is.
    def test_vertex_margin_range(self):
        with self.assertRaises(ValueError) as raised:
            iglic.analyze(BLOCK, vertex_margin=0.5)
        self.assertEqual(str(raised.exception),
                         "vertex_margin: 0.5 must lie in [0, 0.5), a fraction of the edge's length")

    # A file that cannot be read raises OSError; one whose format cannot be told, ValueError.
    def test_files_that_cannot_be_read(self):
        with self.assertRaises(OSError) as raised:
            iglic.analyze("no-such-objects.json")
        self.assertEqual(str(raised.exception),
                         "cannot read no-such-objects.json: No such file or directory")
        with self.assertRaises(ValueError) as raised:
            iglic.analyze(sample("paper-grasps.csv"))
        self.assertIn("give input_format=", str(raised.exception))

    # An unknown key is warned about, as the CLI warns, and the object is analysed.
    def test_unknown_keys_are_warned_about(self):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            record = iglic.analyze(dict(BLOCK, colour="red"))
        self.assertEqual(record["outcome"], "jam")
        self.assertEqual(len(caught), 1)
        self.assertIn('"colour"', str(caught[0].message))


@needs_binary
class SameAsTheCli(unittest.TestCase):
    # Every sample file of objects, as a path and as the dicts it holds, gives the CLI's
    # JSON records.
    def test_samples(self):
        for name in ("objects.json", "objects.jsonl", "objects-block.json"):
            expected = cli_records(sample(name))
            self.assertEqual(iglic.analyze(sample(name)), expected, name)
            with open(sample(name)) as file:
                if name.endswith(".jsonl"):
                    given = [json.loads(line) for line in file if line.strip()]
                else:
                    given = json.load(file)
            if isinstance(given, dict) and "objects" in given:
                given = given["objects"]
            got = iglic.analyze(given)
            self.assertEqual(got if isinstance(got, list) else [got], expected, name)

    # Random objects (scripts/random-objects.sh), one per line, give the CLI's records.
    def test_random_objects(self):
        import subprocess
        script = os.path.join(os.path.dirname(sample("x")), "..", "scripts", "random-objects.sh")
        lines = subprocess.run(["bash", script, "300"], capture_output=True, check=True).stdout
        with tempfile.TemporaryDirectory() as scratch:
            path = os.path.join(scratch, "random.jsonl")
            with open(path, "wb") as file:
                file.write(lines)
            self.assertEqual(iglic.analyze(path), cli_records(path, "--keep-going"))
            given = [json.loads(line) for line in lines.decode().splitlines()]
            self.assertEqual(iglic.analyze(given, keep_going=True), cli_records(path, "--keep-going"))

    # The messages are the CLI's for the same document, warnings and errors alike.
    def test_messages_are_the_clis(self):
        objects = [dict(BLOCK, colour="red"), BOWTIE]
        with tempfile.TemporaryDirectory() as scratch:
            path = os.path.join(scratch, "objects")
            with open(path, "w") as file:
                file.write(document_text(objects))
            status, _, stderr = run_iglic("analyze", path, "--input-format", "json",
                                          "--format", "jsonl", check=False)
            self.assertEqual(status, 2)
            cli_lines = [line.replace(path, "objects").removeprefix("iglic: ")
                         for line in stderr.splitlines()]
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                with self.assertRaises(ValueError) as raised:
                    iglic.analyze(objects)
            self.assertEqual([str(w.message) for w in caught], [
                line.removeprefix("warning: ") for line in cli_lines[:-1]])
            self.assertEqual(str(raised.exception), cli_lines[-1])

            _, out, _ = run_iglic("analyze", path, "--input-format", "json", "--format", "jsonl",
                                  "--keep-going", check=False)
            cli = [json.loads(line) for line in out.decode().splitlines()]
            cli[1]["error"] = cli[1]["error"].replace(path, "objects")
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                self.assertEqual(iglic.analyze(objects, keep_going=True), cli)


if __name__ == "__main__":
    unittest.main()
