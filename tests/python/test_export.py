"""export() (src/app/run_export.cpp, through the command table): exactly the text `ludingcal export` prints, for fit results of
one pair and of several (`pairs`, N x N), at the CLI's step (io/export_step.cpp: the fit's dt, or
dt=), with the CLI's refusals (issue 20 items 2 and 4)."""
import pytest

from conftest import SOURCE, load

VERIFY = SOURCE / "tests" / "io" / "verify"


@pytest.mark.parametrize("name,code", [("fit-pair.json", "liggghts-luding"), ("fit-wall.json", "yade"),
                                       ("fit-pairs.json", "liggghts-luding"), ("fit-pairs.json", "mercurydpm"),
                                       ("fit-pairs.json", "aspherix")])
def test_export_of_a_fit_result_is_the_cli_text(cli, lc, name, code):
    r = cli.run("export", VERIFY / name, "--to", code, "-q")
    assert r.returncode == 0, r.stderr
    assert lc.export(load(VERIFY / name), code) == r.stdout


@pytest.mark.parametrize("name", ["fit-pair.json", "fit-pairs.json"])
def test_export_dt_follows_the_cli_rule(cli, lc, name):
    doc = load(VERIFY / name)
    fitted = cli.run("export", VERIFY / name, "--to", "liggghts-luding", "-q").stdout
    dt = (doc["pairs"][0] if "pairs" in doc else doc)["dem"]["dt"]
    assert f"timestep {dt:g}\n" in fitted  # the dt the fit assumed (its dem.dt)
    assert lc.export(doc, "liggghts-luding") == fitted
    r = cli.run("export", VERIFY / name, "--to", "liggghts-luding", "--dt", "5e-7", "-q")
    assert r.returncode == 0, r.stderr
    text = lc.export(doc, "liggghts-luding", dt=5e-7)
    assert text == r.stdout and "timestep 5e-07\n" in text
    # At or above the stability limit 2 sqrt(m*/kp): refused as by the CLI (exit 2 there).
    assert cli.run("export", VERIFY / name, "--to", "liggghts-luding", "--dt", "1", "-q").returncode == 2
    with pytest.raises(lc.InputError, match="stability"):
        lc.export(doc, "liggghts-luding", dt=1.0)


def test_export_of_pairs_refuses_a_missing_pair_like_the_cli(cli, lc, tmp_path):
    doc = load(VERIFY / "fit-pairs.json")
    del doc["pairs"][0]  # bead-bead gone: types [1, 1] have no data
    with pytest.raises(lc.InputError, match=r"types \[1, 1\]"):
        lc.export(doc, "liggghts-luding")
