"""Memory safety of the FMUs under the real master: the crash study (crashsim) run under valgrind
memcheck by tools/valgrind_study.sh, which exits non-zero on any invalid read/write, use of
uninitialised memory, invalid free or definite leak.

This runs the full study (validation and cases 1-5 with their initial-speed searches): about
6.5 minutes under valgrind on an idle 2-core machine (379 s measured), the longest test of the
suite. For a quicker local check: `tools/valgrind_study.sh --only validation,case2` (95 s).
"""

from __future__ import annotations

import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "tools" / "valgrind_study.sh"


def test_crash_study_is_clean_under_valgrind():
    assert SCRIPT.is_file(), f"{SCRIPT} missing"
    r = subprocess.run(["bash", str(SCRIPT)], cwd=ROOT, capture_output=True, text=True,
                       timeout=2400)
    out = r.stdout + r.stderr
    assert r.returncode == 0, f"valgrind_study.sh exited {r.returncode}:\n{out[-20000:]}"
    assert "ERROR SUMMARY: 0 errors" in out, out[-5000:]
    assert "definitely lost: 0 bytes in 0 blocks" in out or "no leaks are possible" in out, out[-5000:]
    assert "valgrind_study: OK" in out, out[-5000:]
