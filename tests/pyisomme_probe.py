"""Runs pyisomme (in its own venv, .venv-pyisomme) for tests/test_criteria.py and prints JSON.

    python pyisomme_probe.py pulse FILE.csv     criteria of a pulse: a CSV `time,value` (value in
                                                g), as pyisomme computes them unfiltered
    python pyisomme_probe.py isomme DIR         reads the ISO-MME data set in DIR: every channel
                                                (code, unit, sampling interval, CFC, time, data)
                                                and pyisomme's criteria of its channels
"""

from __future__ import annotations

import json
import logging
import math
import sys

import numpy as np
import pandas as pd

logging.disable(logging.WARNING)

from pyisomme import Channel, Isomme  # noqa: E402
from pyisomme.calculate import (  # noqa: E402
    calculate_hic,
    calculate_neck_nij,
    calculate_olc,
    calculate_xms,
)


def scalar(ch) -> float:
    v = float(np.asarray(ch.get_data()).ravel()[0])
    return None if math.isnan(v) else v


def pulse(path: str) -> dict:
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    t, a = data[:, 0], data[:, 1]
    ch = Channel(
        "11HEAD0000H3ACRA",
        pd.DataFrame(a, index=t),
        unit="g0",
        info=[("Sampling interval", float(t[1] - t[0]))],
    )
    return {
        "hic15": scalar(calculate_hic(ch, 15)),
        "hic36": scalar(calculate_hic(ch, 36)),
        "xms_3C": scalar(calculate_xms(ch, 3, "C")),
        "xms_3S": scalar(calculate_xms(ch, 3, "S")),
    }


def isomme(folder: str) -> dict:
    m = Isomme().read(folder)
    out = {"test_number": m.test_number, "channels": {}}
    for c in m.channels:
        out["channels"][str(c.code)] = {
            "unit": str(c.unit),
            "sampling_interval": c.info.get("Sampling interval"),
            "cfc": c.info.get("Channel frequency class"),
            "time": [float(x) for x in c.data.index],
            "data": [float(x) for x in c.get_data()],
        }
    head = m.get_channel("?1HEAD0000??ACRA")
    chest = m.get_channel("?1CHST0000??ACRC").convert_unit("g0")
    fz = m.get_channel("?1NECKUP00??FOZB")
    my = m.get_channel("?1NECKUP00??MOYB")
    v = m.get_channel("?0VEHCCG0000VEX0")
    nij = calculate_neck_nij(fz, my, oop=False)
    head0 = m.get_channel("?1HEAD0000??ACR0")
    out["criteria"] = {
        "hic15": scalar(calculate_hic(head, 15)),
        "hic36": scalar(calculate_hic(head, 36)),
        "chest_3ms_C": scalar(calculate_xms(chest, 3, "C")),
        "chest_3ms_S": scalar(calculate_xms(chest, 3, "S")),
        "nij": scalar(nij[5]),
        "olc_g": scalar(calculate_olc(v)[0].convert_unit("g0")),
        # pyisomme's own SAE J211 filter of the unfiltered head channel
        "head_cfc1000_by_pyisomme": [
            float(x) for x in head0.cfc("A", method="SAE-J211-1").get_data()
        ],
    }
    return out


if __name__ == "__main__":
    mode, arg = sys.argv[1], sys.argv[2]
    print(json.dumps({"pulse": pulse, "isomme": isomme}[mode](arg)))
