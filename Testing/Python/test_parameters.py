# SPDX-License-Identifier: BSD-3-Clause
"""One source per parameter: the plugin's property files, the C++ filters, the
composite, the command line and the README agree on every parameter."""
import os
import re

import pytest

import centerlinevote as cv
from centerlinevote import parameters as params

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
ALGORITHM_KEYS = None


def printed_parameters(instance):
    """The parameters a filter prints (PrintSelf prints every one): keys with a Get and a Set."""
    from vtkmodules.vtkCommonExecutionModel import vtkPolyDataAlgorithm

    def keys(obj):
        return {line.split(":")[0].strip() for line in str(obj).splitlines() if ":" in line}

    own = keys(instance) - keys(vtkPolyDataAlgorithm())
    return {k for k in own if hasattr(instance, "Set" + k) and hasattr(instance, "Get" + k)} - {
        "Controller"
    }


@pytest.mark.parametrize("stage,cls", params.STAGES)
def test_each_filter_parameter_has_one_property(stage, cls):
    names = [p.name for p in params.parameters(stage)]
    assert len(names) == len(set(names))
    assert set(names) == printed_parameters(getattr(cv, cls)())


@pytest.mark.parametrize("p", params.parameters(), ids=repr)
def test_property_defaults_are_the_filters(p):
    assert float(p.xml_default) == float(p.default())


@pytest.mark.parametrize("p", params.parameters(), ids=repr)
def test_property_ranges_are_the_clamps(p):
    f = getattr(cv, params.filter_class(p.stage))()
    setter, getter = getattr(f, "Set" + p.name), getattr(f, "Get" + p.name)
    if p.boolean:
        return
    if p.minimum is None and not p.choices:
        if "at least 1" in p.documentation:
            # ParaView has no range domain for IdType properties: the documentation says it.
            assert p.kind == "int"
            setter(0)
            assert getter() == 1
        else:  # no range: any value is kept
            for value in (-12345, 12345):
                setter(value)
                assert getter() == value
        return
    low = p.minimum if p.minimum is not None else min(p.choices.values())
    high = p.maximum if p.maximum is not None else (max(p.choices.values()) if p.choices else None)
    setter(low - 1)
    assert getter() == low
    if high is not None:
        setter(high + 1)
        assert getter() == high
    else:  # no upper bound: a large value is kept
        large = 1e299 if p.kind == "double" else 2**31 - 1  # VTK_DOUBLE_MAX, VTK_INT_MAX
        setter(large)
        assert getter() == large


def assembled_xml():
    """CenterlineVote.xml.in with its includes, as ParaViewPlugin/CMakeLists.txt makes it."""
    folder = os.path.join(ROOT, "ParaViewPlugin")
    with open(os.path.join(folder, "CenterlineVote.xml.in")) as f:
        text = f.read()
    for marker, name in set(re.findall(r"(<!-- @include (\S+) -->)", text)):
        with open(os.path.join(folder, name)) as f:
            text = text.replace(marker, f.read())
    return text


def test_each_proxy_has_its_filters_properties_and_the_composite_all():
    import xml.etree.ElementTree as ElementTree

    root = ElementTree.fromstring(assembled_xml())
    proxies = {p.get("class"): p for p in root.iter("SourceProxy")}
    kinds = tuple(params._KINDS)

    def names(cls):
        return [e.get("name") for e in proxies[cls] if e.tag in kinds]

    for stage, cls in params.STAGES:
        assert names(cls) == [p.name for p in params.parameters(stage)]
    assert names("vtkCenterlineExtraction") == [p.name for p in params.parameters()]


def test_the_composite_prints_its_own_parameters():
    stage, cls = params.COMPOSITE
    printed = {
        line.split(":")[0].strip()
        for line in str(getattr(cv, cls)()).splitlines()
        if line.startswith("  ") and not line.startswith("   ") and ":" in line
    }
    assert {p.name for p in params.parameters(stage)} <= printed


def test_the_composite_forwards_every_parameter():
    composite = cv.vtkCenterlineExtraction()
    for p in params.parameters():
        assert getattr(composite, "Get" + p.name)() == p.default()
        if p.stage == params.COMPOSITE[0]:
            continue  # its own, not forwarded
        inner = getattr(composite, "Get%sFilter" % p.stage)()
        value = 1 if p.boolean else (p.maximum if p.maximum is not None else 7)
        getattr(composite, "Set" + p.name)(value)
        assert getattr(inner, "Get" + p.name)() == getattr(composite, "Get" + p.name)()


def readme_table():
    with open(os.path.join(ROOT, "README.md")) as f:
        text = f.read()
    table = text[text.index("| parameter | filter |") :]
    rows = []
    for line in table.splitlines()[2:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip("|").split("|")]
        rows.append(cells)
    return rows


def test_the_readme_table_lists_every_parameter_with_its_default():
    documented = {}
    for cells in readme_table():
        names = re.findall(r"`([A-Z][A-Za-z]+)`", cells[0])
        default = cells[3].split(",")
        for k, name in enumerate(names):
            documented[name] = default[min(k, len(default) - 1)].strip()
    every = params.parameters()
    assert set(documented) == {p.name for p in every}
    for p in every:
        text = documented[p.name].replace(" ", "")
        if p.boolean:
            assert text.startswith("on" if p.default() else "off"), p.name
        elif p.choices:
            name = {v: k for k, v in p.choices.items()}[p.default()]
            assert text.startswith(name), p.name
        else:
            number = re.match(r"[0-9.]+", text).group(0)
            assert float(number) == float(p.default()), p.name
