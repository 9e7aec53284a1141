"""`gait run --signals arrow`: the Arrow IPC stream pyarrow reads holds the same signals as the
run's signals.csv, bit for bit, column for column."""

import csv
import subprocess

import numpy as np
import pyarrow.ipc

from conftest import FMU_DIR, GAIT


def run(fmt, out):
    subprocess.run([GAIT, "run", "normal", "--out", str(out), "--fmu-dir", str(FMU_DIR), "--quiet", "--no-plots",
                    "--signals", fmt], check=True)


def test_the_arrow_stream_holds_the_csv_signals_bit_for_bit(tmp_path):
    run("csv", tmp_path / "csv")
    run("arrow", tmp_path / "arrow")
    assert not (tmp_path / "arrow" / "signals.csv").exists()
    table = pyarrow.ipc.open_stream(str(tmp_path / "arrow" / "signals.arrows")).read_all()
    with open(tmp_path / "csv" / "signals.csv", newline="") as f:
        rows = csv.reader(f)
        header = next(rows)
        values = np.array([[float(x) for x in row] for row in rows])
    assert table.column_names == header
    assert table.num_rows == values.shape[0] == 6001
    for k, name in enumerate(header):
        column = table.column(name).to_numpy()
        assert column.dtype == np.float64
        # the CSV's shortest round-trip floats read back to the same bits
        assert np.array_equal(column.view(np.uint64), values[:, k].view(np.uint64)), name
