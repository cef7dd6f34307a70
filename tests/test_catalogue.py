"""The line-type catalogue against its published coefficients and against MoorPy's own helper.

The reference numbers are computed here by hand from the coefficients as the sources publish
them (MoorPy 1.3.0 moorpy/library/MoorProps_default.yaml; the OrcaFlex wizard coefficients in
te/m and kN as recorded in moorpy/MoorProps.py; DNV-OS-E302 in kN with d in mm), not by calling
the catalogue.
"""
import math

import pytest

from mooring import LineType, MooringInputError, catalogue

RHO = 1025.0
G = 9.81


# kind -> function of d (m) giving (mass kg/m, EA N, volume-equivalent diameter m), written from
# the sources' own units.
def _studless(d):    # MoorPy 'chain': mass_d2 20.0e3, EA_d2 85.6e9, EA_d3 -3.93e7, dvol_dnom 1.80
    return 20.0e3 * d ** 2, 85.6e9 * d ** 2 - 3.93e7 * d ** 3, 1.80 * d


def _studlink(d):    # MoorPy 'chain_studlink': mass_d2 21.9e3, EA_d2 88.0e9, dvol_dnom 1.89
    return 21.9e3 * d ** 2, 88.0e9 * d ** 2, 1.89 * d


def _six_strand(d):  # OrcaFlex wizard, IWRC: 3.9897 d^2 te/m, 4.04e7 d^2 kN, OD 0.80 d
    return 3.9897 * d ** 2 * 1000.0, 4.04e7 * d ** 2 * 1000.0, 0.80 * d


def _spiral(d):      # MoorPy 'wire': mass_d2 5293, EA_d2 97.1e9, dvol_dnom 1.18
    return 5293.0 * d ** 2, 97.1e9 * d ** 2, 1.18 * d


def _polyester(d):   # MoorPy 'polyester': mass_d2 679, MBL_d2 308e6, EA_MBL 14, density 1380
    mass = 679.0 * d ** 2
    return mass, 14.0 * 308e6 * d ** 2, math.sqrt(mass / (1380.0 * math.pi / 4.0))


REFERENCE = {"studless_chain": _studless, "studlink_chain": _studlink,
             "six_strand_wire": _six_strand, "spiral_strand_wire": _spiral, "polyester": _polyester}


def test_kinds_lists_the_five_kinds():
    assert catalogue.kinds() == ("studless_chain", "studlink_chain", "six_strand_wire",
                                 "spiral_strand_wire", "polyester")


@pytest.mark.parametrize("kind", list(REFERENCE))
@pytest.mark.parametrize("d", [0.044, 0.076, 0.152])
def test_line_type_matches_published_coefficients(kind, d):
    lt = catalogue.line_type(kind, d)
    mass, ea, dvol = REFERENCE[kind](d)
    assert isinstance(lt, LineType)
    assert lt.mass_per_length == pytest.approx(mass, rel=1e-12)
    assert lt.ea == pytest.approx(ea, rel=1e-12)
    assert lt.diameter == pytest.approx(dvol, rel=1e-12)
    # and the submerged weight follows the house convention w = (m - rho pi d^2/4) g
    assert lt.weight_in_water(RHO) == pytest.approx((mass - RHO * math.pi * dvol ** 2 / 4) * G,
                                                    rel=1e-12)


def test_spot_values_worked_by_hand():
    # 76 mm studless chain: 20e3 * 0.076^2 = 115.52 kg/m; d_vol 0.1368 m
    lt = catalogue.line_type("studless_chain", 0.076)
    assert lt.mass_per_length == pytest.approx(115.52, rel=1e-12)
    assert lt.diameter == pytest.approx(0.1368, rel=1e-12)
    assert lt.ea == pytest.approx(494.4256e6 - 17251.7568, rel=1e-12)
    # 100 mm six-strand wire: 3.9897 * 0.01 te/m = 39.897 kg/m; 4.04e7 * 0.01 kN = 404 MN
    lt = catalogue.line_type("six_strand_wire", 0.1)
    assert lt.mass_per_length == pytest.approx(39.897, rel=1e-12)
    assert lt.ea == pytest.approx(404e6, rel=1e-12)
    # polyester volume ratio sqrt(4 * 679 / (pi * 1380)) = 0.79150
    assert catalogue.line_type("polyester", 1.0 / 8).diameter * 8 == pytest.approx(0.79150, abs=5e-6)


@pytest.mark.parametrize("grade, c", [("R3", 0.0223), ("R3S", 0.0249), ("R4", 0.0274),
                                      ("R4S", 0.0304), ("R5", 0.0320)])
@pytest.mark.parametrize("kind", ["studless_chain", "studlink_chain"])
def test_chain_breaking_load_is_dnv_in_mm_and_kn(kind, grade, c):
    for dmm in (50.0, 120.0):
        expected_kn = c * dmm ** 2 * (44.0 - 0.08 * dmm)
        assert catalogue.breaking_load(kind, dmm / 1000, grade=grade) == \
            pytest.approx(expected_kn * 1000.0, rel=1e-12)


def test_rope_breaking_loads():
    d = 0.09
    assert catalogue.breaking_load("six_strand_wire", d) == pytest.approx(633358 * d ** 2 * 1000, rel=1e-12)
    assert catalogue.breaking_load("spiral_strand_wire", d) == pytest.approx(1022e6 * d ** 2, rel=1e-12)
    assert catalogue.breaking_load("polyester", d) == pytest.approx(308e6 * d ** 2, rel=1e-12)


def test_default_chain_grade_is_r4_and_grade_does_not_change_the_line_type():
    d = 0.1
    assert catalogue.breaking_load("studless_chain", d) == catalogue.breaking_load(
        "studless_chain", d, grade="r4")
    assert catalogue.breaking_load("studless_chain", d, grade="R5") > catalogue.breaking_load(
        "studless_chain", d, grade="R3")
    assert catalogue.line_type("studless_chain", d, grade="R3") == catalogue.line_type(
        "studless_chain", d, grade="R5")


@pytest.mark.parametrize("spelling, kind", [("Six-strand wire rope", "six_strand_wire"),
                                            ("spiral strand", "spiral_strand_wire"),
                                            ("STUDLINK_CHAIN", "studlink_chain"),
                                            ("polyester rope", "polyester")])
def test_kind_spellings(spelling, kind):
    assert catalogue.line_type(spelling, 0.08) == catalogue.line_type(kind, 0.08)


def test_unknown_kind_lists_the_valid_ones():
    with pytest.raises(MooringInputError) as e:
        catalogue.line_type("nylon", 0.1)
    msg = str(e.value)
    assert "'nylon'" in msg
    for k in catalogue.kinds():
        assert k in msg
    with pytest.raises(MooringInputError, match="kind must be a str"):
        catalogue.line_type(None, 0.1)


@pytest.mark.parametrize("d", [0.0, -0.076, float("nan"), float("inf"), "abc", None, True])
def test_bad_diameters(d):
    with pytest.raises(MooringInputError, match="diameter"):
        catalogue.line_type("studless_chain", d)
    with pytest.raises(MooringInputError, match="diameter"):
        catalogue.breaking_load("polyester", d)


def test_diameter_in_millimetres_is_caught():
    with pytest.raises(MooringInputError, match=r"diameter=76 m .*metres \(76 mm is 0.076\)"):
        catalogue.line_type("studless_chain", 76)
    catalogue.line_type("polyester", 0.5)   # the edge of the range is accepted


def test_grade_errors():
    with pytest.raises(MooringInputError, match=r"unknown chain grade 'R9'.*R3, R3S, R4, R4S, R5"):
        catalogue.line_type("studlink_chain", 0.1, grade="R9")
    with pytest.raises(MooringInputError, match=r"grade applies to chain only.*'polyester'"):
        catalogue.breaking_load("polyester", 0.1, grade="R4")


# ----------------------------------------------------------------- cross-check against MoorPy

MOORPY_MATERIAL = {"studless_chain": "chain", "studlink_chain": "chain_studlink",
                   "spiral_strand_wire": "wire", "polyester": "polyester"}


@pytest.mark.parametrize("kind", list(MOORPY_MATERIAL))
@pytest.mark.parametrize("dmm", [40.0, 76.0, 150.0])
def test_against_moorpy_getlineprops(kind, dmm):
    """MoorPy 1.3's moorpy.helpers.getLineProps with its default library.

    Same coefficients, so mass, EA, volume diameter and wet weight agree to round-off
    (rel 1e-9). The chain breaking load differs in kind: MoorPy's R4 cubic fit
    (-2.19e9 d^3 + 1.21e9 d^2 + 911 d) against DNV-OS-E302's R4 formula here; ours is lower by
    0.38 % at 20 mm growing to 0.53 % at 150 mm (0.62 % at 200 mm), so the tolerance is 1 %.
    """
    helpers = pytest.importorskip("moorpy.helpers")
    mp = helpers.getLineProps(dmm, MOORPY_MATERIAL[kind], source="default", rho=RHO, g=G)
    d = dmm / 1000
    lt = catalogue.line_type(kind, d)
    assert lt.mass_per_length == pytest.approx(mp["m"], rel=1e-9)
    assert lt.ea == pytest.approx(mp["EA"], rel=1e-9)
    assert lt.diameter == pytest.approx(float(mp["d_vol"]), rel=1e-9)
    assert lt.weight_in_water(RHO) == pytest.approx(float(mp["w"]), rel=1e-9)
    rel = 1e-2 if kind.endswith("chain") else 1e-9
    assert catalogue.breaking_load(kind, d) == pytest.approx(mp["MBL"], rel=rel)
