"""The fmpy contender of `cargo xtask bench`: a Gauss-Seidel master over fmpy's FMU2Slave, written the
way a competent fmpy user who cares about speed would write it.

    python bench_fmpy.py SYSTEM.ssd --stop-time 10 --step 0.002 [--record plant.payload.p[1],...] [--calls raw]

It reads the SSD (components, their parameter bindings and .ssv files, connections, the osp
FixedStepAlgorithm step, which must be `--step`), instantiates every FMU with FMU2Slave, and steps the components in the
SSD's order (the order `cosim --algorithm gauss-seidel` takes when the connections form one cycle):
each sets its inputs with one setReal per incoming link, steps, and reads its outputs with one
getReal per outgoing link, the value references of every link built once (`--calls api`, the
default: FMU2Slave.getReal/setReal, which build their ctypes arrays per call). `--calls raw` goes one
step further: FMU2Slave's fmi2GetReal/fmi2SetReal on ctypes buffers built once, a link's destination
set straight from the buffer its source was read into (no Python lists in the loop). The `--record`
signals are read once per step into a preallocated numpy table.

Timed: from fmi2SetupExperiment to the last fmi2DoStep (initialization and the loop; not the FMUs'
loading and instantiation). Prints one JSON object: wall_seconds, steps, final (each recorded signal
at the stop time).
"""

import argparse
import ctypes
import json
import pathlib
import time
import xml.etree.ElementTree as ET

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
INIT_PASSES = 20  # cosim's bound on the initialization fixed point


def parameters(binding, ssd_dir):
    """{name: (type, text)} of one ParameterBinding: its .ssv file or its inline values."""
    source = binding.get("source")
    root = ET.parse(ssd_dir / source).getroot() if source else binding
    found = {}
    for p in root.iter(f"{SSV}Parameter"):
        (value,) = list(p)
        found[p.get("name")] = (value.tag.removeprefix(SSV), value.get("value"))
    return found


def read_system(ssd):
    """(components [(name, fmu, {parameter: (type, text)})], connections, step in s)."""
    root = ET.parse(ssd).getroot()
    components = []
    for c in root.iter(f"{SSD}Component"):
        bound = {}
        for b in c.iter(f"{SSD}ParameterBinding"):
            if b.get("source") or b.find(f"{SSD}ParameterValues") is not None:
                bound.update(parameters(b, ssd.parent))
        components.append((c.get("name"), ssd.parent / c.get("source"), bound))
    connections = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"),
                    c.get("endConnector")) for c in root.iter(f"{SSD}Connection")]
    steps = [e.get("baseStepSize") for e in root.iter() if e.tag.endswith("FixedStepAlgorithm")]
    if not steps:
        raise ValueError(f"{ssd}: no osp FixedStepAlgorithm baseStepSize")
    return components, connections, float(steps[0])


class Component:
    """One instantiated FMU with its variables by name."""

    def __init__(self, name, fmu, bound):
        md = read_model_description(str(fmu))
        self.name, self.bound = name, bound
        self.variables = {v.name: v for v in md.modelVariables}
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu)),
                               modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.slave.instantiate()
        self.incoming, self.outgoing = [], []

    def reals(self, names):
        """A prebuilt ctypes array of the value references of Real variables `names`."""
        for n in names:
            if self.variables[n].type != "Real":
                raise ValueError(f"{self.name}.{n} is not a Real")
        return (ctypes.c_uint32 * len(names))(*(self.variables[n].valueReference for n in names))

    def set_parameters(self):
        s = self.slave
        for name, (kind, text) in self.bound.items():
            vr = [self.variables[name].valueReference]
            if kind == "Real":
                s.setReal(vr, [float(text)])
            elif kind == "Integer":
                s.setInteger(vr, [int(text)])
            elif kind == "Boolean":
                s.setBoolean(vr, [text == "true"])
            else:
                s.setString(vr, [text])


class Link:
    """The Real connections from one component to another: read together, set together, through
    FMU2Slave.getReal/setReal on value-reference lists built once."""

    def __init__(self, source, target, pairs):
        self.source, self.target = source, target
        self.source_vrs = source.reals([a for a, _ in pairs])
        self.target_vrs = target.reals([b for _, b in pairs])
        self.source_list, self.target_list = list(self.source_vrs), list(self.target_vrs)
        self.n = len(pairs)
        self.values = (ctypes.c_double * self.n)()

    def read(self):
        self.values = self.source.slave.getReal(self.source_list)

    def write(self):
        self.target.slave.setReal(self.target_list, self.values)

    def snapshot(self):
        return list(self.values)


class RawLink(Link):
    """The same through the raw fmi2GetReal/fmi2SetReal on the link's one ctypes buffer."""

    def read(self):
        s = self.source.slave
        s.fmi2GetReal(s.component, self.source_vrs, self.n, self.values)

    def write(self):
        s = self.target.slave
        s.fmi2SetReal(s.component, self.target_vrs, self.n, self.values)


def wire(components, connections, link_type):
    by_name = {c.name: c for c in components}
    pairs = {}
    for a, x, b, y in connections:
        pairs.setdefault((a, b), []).append((x, y))
    for (a, b), p in pairs.items():
        link = link_type(by_name[a], by_name[b], p)
        by_name[a].outgoing.append(link)
        by_name[b].incoming.append(link)


def initialize(components, stop_time):
    for c in components:
        c.slave.setupExperiment(startTime=0.0, stopTime=stop_time)
        c.set_parameters()
        c.slave.enterInitializationMode()
    links = [link for c in components for link in c.outgoing]
    for _ in range(INIT_PASSES):
        before = [link.snapshot() for link in links]
        for link in links:
            link.read()
            link.write()
        if before == [link.snapshot() for link in links]:
            break
    for c in components:
        c.slave.exitInitializationMode()
    for link in links:
        link.read()


def recorder(components, record):
    """(component, vrs as ctypes array and as list, buffer, numpy view of it) per component with
    recorded signals."""
    by_name = {c.name: c for c in components}
    wanted = {}
    for qualified in record:
        comp, var = qualified.split(".", 1)
        wanted.setdefault(comp, []).append(var)
    out = []
    for comp, names in wanted.items():
        buf = (ctypes.c_double * len(names))()
        vrs = by_name[comp].reals(names)
        out.append((by_name[comp], vrs, list(vrs), buf, np.ctypeslib.as_array(buf)))
    return out


def run(ssd, stop_time, step, record, raw):
    specs, connections, h = read_system(ssd)
    if h != step:
        raise ValueError(f"{ssd} steps by {h} s, not {step} s")
    components = [Component(*s) for s in specs]
    wire(components, connections, RawLink if raw else Link)
    steps = round(stop_time / h)
    table = np.empty((steps + 1, len(record)))
    recorded = recorder(components, record)
    started = time.perf_counter()
    initialize(components, stop_time)
    for n in range(steps + 1):
        col = 0
        for comp, vrs, vr_list, buf, view in recorded:
            if raw:
                comp.slave.fmi2GetReal(comp.slave.component, vrs, len(buf), buf)
                table[n, col:col + len(buf)] = view
            else:
                table[n, col:col + len(buf)] = comp.slave.getReal(vr_list)
            col += len(buf)
        if n == steps:
            break
        t = n * h
        for c in components:
            for link in c.incoming:
                link.write()
            c.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            for link in c.outgoing:
                link.read()
    wall = time.perf_counter() - started
    for c in components:
        c.slave.terminate()
        c.slave.freeInstance()
    return {"wall_seconds": wall, "steps": steps,
            "final": dict(zip(record, table[steps].tolist()))}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("ssd", type=pathlib.Path)
    parser.add_argument("--stop-time", type=float, required=True)
    parser.add_argument("--step", type=float, required=True)
    parser.add_argument("--record", default="", help="comma-separated component.variable names")
    parser.add_argument("--calls", choices=("api", "raw"), default="api")
    args = parser.parse_args()
    record = [r for r in args.record.split(",") if r]
    print(json.dumps(run(args.ssd, args.stop_time, args.step, record, args.calls == "raw")))


if __name__ == "__main__":
    main()
