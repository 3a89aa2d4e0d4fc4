#!/usr/bin/env python3
"""scripts/sass-mix.py on a hand-made SASS listing (cuobjdump -sass's format).

usage: sass_mix_test.py PATH/TO/sass-mix.py
"""
import importlib.util
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = sys.argv.pop(1)
spec = importlib.util.spec_from_file_location("sass_mix", SCRIPT)
sass_mix = importlib.util.module_from_spec(spec)
spec.loader.exec_module(sass_mix)

# An outer loop (0x0010-0x00c0) holding an inner one (0x0030-0x00a0), then a trap spin of one
# instruction that is no loop. Encodings and the second comment column as cuobjdump writes them.
LISTING = """
        code for sm_90
                Function : isotrace_render
        /*0000*/                   MOV R1, c[0x0][0x28] ;                 /* 0x00000a0000017a02 */
                                                                          /* 0x000fe40000000f00 */
        /*0010*/                   FFMA R2, R3, R4, R5 ;                  /* 0x0000000403027223 */
        /*0020*/                   ISETP.GE.AND P0, PT, R6, 0x1, PT ;     /* 0x000000010600780c */
        /*0030*/                   FADD R2, R2, R7 ;                      /* 0x0000000702027221 */
        /*0040*/                   FMUL R2, R2, 0.5 ;                     /* 0x3f00000002027820 */
        /*0050*/                   FSETP.GEU.AND P1, PT, R2, RZ, PT ;     /* 0x000000ff0200720b */
        /*0060*/                   MUFU.RCP R8, R2 ;                      /* 0x0000000200087308 */
        /*0070*/                   LDL R9, [R1] ;                         /* 0x0000000001097983 */
        /*0080*/                   FMNMX R9, R9, R2, !PT ;                /* 0x0000000209097209 */
        /*0090*/                   IADD3 R6, R6, -0x1, RZ ;               /* 0xffffffff06067810 */
        /*00a0*/               @P1 BRA 0x30 ;                             /* 0xfffffffc00887947 */
        /*00b0*/                   FFMA R3, R3, R2, R3 ;                  /* 0x0000000203037223 */
        /*00c0*/               @!P0 BRA 0x10 ;                            /* 0xfffffff400d08947 */
        /*00d0*/                   EXIT ;                                 /* 0x000000000000794d */
        /*00e0*/                   BRA 0xe0;                              /* 0xfffffff000007947 */
"""


class SassMix(unittest.TestCase):
    def setUp(self):
        fd, self.path = tempfile.mkstemp(suffix=".sass")
        with os.fdopen(fd, "w") as f:
            f.write(LISTING)
        self.ins = sass_mix.read(self.path)

    def tearDown(self):
        os.unlink(self.path)

    def test_every_instruction_is_read_with_its_address_and_predicates_dropped(self):
        self.assertEqual(len(self.ins), 15)
        self.assertEqual(self.ins[0][:2], (0x0, "MOV"))
        self.assertEqual(self.ins[10][:2], (0xA0, "BRA"))

    def test_floor_operations_and_the_ceiling(self):
        # FFMA 2 + 2, FADD 1, FMUL 1, FMNMX 1 = 7 operations in 15 slots: 7 / 30.
        n, classes, ops, ceiling = sass_mix.mix(self.ins)
        self.assertEqual((n, ops), (15, 7))
        self.assertAlmostEqual(ceiling, 100.0 * 7 / 30)
        self.assertEqual(classes["fp32"], 6)  # FSETP is FP32 work the floor does not count
        self.assertEqual(classes["mufu"], 1)
        self.assertEqual(classes["local"], 1)
        self.assertEqual(classes["ctrl"], 4)

    def test_loops_nest_and_a_spin_is_no_loop(self):
        out = subprocess.run([sys.executable, SCRIPT, self.path, "fixture"], check=True,
                             capture_output=True, text=True).stdout.splitlines()
        self.assertTrue(out[0].startswith("fixture kernel"))
        loops = [l for l in out if l.startswith("  loop")]
        self.assertEqual(len(loops), 2, out)
        self.assertIn("00030-000a0", loops[0])
        self.assertIn("     8 inst", loops[0])
        self.assertIn("00010-000c0", loops[1])
        self.assertIn("    12 inst", loops[1])
        # The outer loop's own body: 0x10, 0x20, 0xb0, 0xc0 (FFMA 2 + FFMA 2 = 4 ops, 4 slots).
        body = [l for l in out if "its own body" in l]
        self.assertEqual(len(body), 1, out)
        self.assertIn("     4 inst      4 fp32 ops  ceiling  50.0 %", body[0])


if __name__ == "__main__":
    unittest.main(verbosity=2)
