#!/usr/bin/env python3
"""scripts/ncu-table.py on the torus kernel's Nsight Compute CSV from an H200 (the metrics
scripts/gpu/profile.sh asks for, other columns dropped), and on the same with the older unit
names.

usage: ncu_table_test.py PATH/TO/ncu-table.py PATH/TO/ncu-torus-fmad-h200.csv
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

SCRIPT, FIXTURE = sys.argv.pop(1), sys.argv.pop(1)


def table(folder):
    return subprocess.run([sys.executable, SCRIPT, folder], check=True, capture_output=True,
                          text=True).stdout


def row(text, name):
    return next(l.split() for l in text.splitlines() if l.startswith(name + " "))


class NcuTable(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, self.dir)

    def test_reads_the_time_in_microseconds_and_every_counter(self):
        shutil.copy(FIXTURE, os.path.join(self.dir, "torus-fmad.csv"))
        out = table(self.dir)
        # "117,248" ns: the thousands separator is read, the unit turned into microseconds.
        self.assertEqual(row(out, "torus-fmad")[1:5], ["117.25", "94.23", "88.87", "3.51"])
        self.assertEqual(row(out, "torus-fmad")[-3:], ["56.00", "13.64", "8.62"])
        stalls = next(l for l in out.splitlines()[2:] if l.startswith("torus-fmad "))
        self.assertTrue(stalls.split()[1:3] == ["not_selected", "2.95"], stalls)

    def test_reads_the_older_unit_names_and_skips_the_details_pages(self):
        with open(FIXTURE) as f:
            head, units, values = f.read().splitlines()
        with open(os.path.join(self.dir, "torus-fmad.csv"), "w") as f:
            f.write("\n".join([head, units.replace('"ns"', '"nsecond"'), values]) + "\n")
        with open(os.path.join(self.dir, "torus-fmad.details.csv"), "w") as f:
            f.write('"not","a","raw","page"\n')
        out = table(self.dir)
        self.assertEqual(row(out, "torus-fmad")[1], "117.25")
        self.assertFalse(any(l.startswith("torus-fmad.details") for l in out.splitlines()))

    def test_prints_nothing_for_a_folder_without_profiles(self):
        self.assertEqual(table(self.dir), "")


if __name__ == "__main__":
    unittest.main()
