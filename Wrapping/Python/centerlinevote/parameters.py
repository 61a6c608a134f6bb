# SPDX-License-Identifier: BSD-3-Clause
"""The method's parameters, from one source each.

Names, units, documentation and ranges come from the ParaView plugin's property
files (``ParaViewPlugin/Properties/*.xml``, shipped in this package), which the
tests check against the C++ setters; defaults come from the C++ filters
themselves. The command line tool builds its options from this list.
"""
import functools
import os
import xml.etree.ElementTree as ElementTree

#: The filters the composite runs: their property file and their class (an image's
#: surface, the three steps, then the measures).
STAGES = (
    ("ImageSurface", "vtkImageSurface"),
    ("Accumulation", "vtkNormalAccumulation"),
    ("Confidence", "vtkAccumulationConfidence"),
    ("Graph", "vtkGeodesicCenterlineGraph"),
    ("Geometry", "vtkCenterlineGeometry"),
)
#: The composite's own parameters (its switches), in a property file of their own.
COMPOSITE = ("Extraction", "vtkCenterlineExtraction")


def filter_class(stage):
    """The name of the class whose parameters a property file holds."""
    return dict(STAGES + (COMPOSITE,))[stage]


_KINDS = {
    "DoubleVectorProperty": "double",
    "IntVectorProperty": "int",
    "IdTypeVectorProperty": "int",
}


def snake_case(name):
    """AccumulationDistance -> accumulation_distance: the parameter's name in Python."""
    return "".join("_" + c.lower() if c.isupper() else c for c in name).lstrip("_")


def properties_folder():
    """Where the property files are: beside this module (the build and install copy them there)."""
    here = os.path.dirname(os.path.abspath(__file__))
    folder = os.path.join(here, "Properties")
    if not os.path.isdir(folder):
        raise FileNotFoundError(
            "the parameter files (Properties/*.xml) are not installed beside %s" % here
        )
    return folder


class Parameter:
    """One parameter of one filter, as its property file and its C++ class describe it."""

    def __init__(self, stage, element):
        self.stage = stage
        self.name = element.get("name")
        self.kind = _KINDS[element.tag]
        self.xml_default = element.get("default_values")
        self.advanced = element.get("panel_visibility") == "advanced"
        self.group = None  # the label of its PropertyGroup in the panel (set by _read)
        doc = element.find("Documentation")
        self.documentation = " ".join((doc.text or "").split()) if doc is not None else ""
        self.minimum = self.maximum = None
        self.choices = {}
        self.boolean = element.find("BooleanDomain") is not None
        for domain in element:
            if domain.tag in ("DoubleRangeDomain", "IntRangeDomain"):
                cast = float if domain.tag == "DoubleRangeDomain" else int
                if domain.get("min") is not None:
                    self.minimum = cast(domain.get("min"))
                if domain.get("max") is not None:
                    self.maximum = cast(domain.get("max"))
            elif domain.tag == "EnumerationDomain":
                self.choices = {e.get("text").lower(): int(e.get("value")) for e in domain}

    @property
    def summary(self):
        """The first sentence of the documentation."""
        text = self.documentation
        end = text.find(". ")
        return text if end < 0 else text[: end + 1]

    def default(self):
        """The C++ default: what a new filter of its class holds."""
        import centerlinevote

        value = getattr(getattr(centerlinevote, filter_class(self.stage))(), "Get" + self.name)()
        return bool(value) if self.boolean else value

    def __repr__(self):
        return "Parameter(%s.%s)" % (self.stage, self.name)


def parameters(stage=None):
    """The parameters of one property file ("Accumulation", "Confidence", "Graph", "Geometry",
    "Extraction"), or of all of them in that order: every parameter of the composite."""
    return list(_read(stage))


@functools.lru_cache(maxsize=None)
def _read(stage):
    """The property files, read once (the command line asks for them several times)."""
    found = []
    for name, _ in STAGES + (COMPOSITE,):
        if stage not in (None, name):
            continue
        with open(os.path.join(properties_folder(), name + ".xml")) as f:
            # A fragment (several elements), included as it is in the proxies' XML.
            root = ElementTree.fromstring("<Properties>" + f.read() + "</Properties>")
        groups = {p.get("name"): g.get("label") for g in root.iter("PropertyGroup") for p in g}
        for e in root:
            if e.tag in _KINDS:
                found.append(Parameter(name, e))
                found[-1].group = groups.get(found[-1].name)
    return tuple(found)
