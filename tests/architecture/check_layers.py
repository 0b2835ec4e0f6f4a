#!/usr/bin/env python3
"""The layer rule of docs/architecture.md, checked over the build's real link graph and the
sources' includes:

  core -> kinematics -> {sim models, arm_control, force_sensing, base_control} -> scenario
       -> processes and the CLI

- The controller libraries (and their parameter libraries) and the kinematics are pure: their link
  closure reaches no OpenCV, JSON, DDS (phri_core, phri_msgs, Fast DDS), simulator, scenario layer
  or other controller; their sources and headers include none of them.
- The simulator's models (phri_sim) reach no controller.
- The scenario schema reaches no controller; the scenario layer reaches no DDS.
- phri-sim reaches no controller; only executables reach the DDS layer.
- Perception (phri_camera, phri_perception) reaches no DDS, JSON, simulator, scenario layer or
  controller; the simulator's camera (phri_sim_camera) reaches no perception pipeline.
- The drivers' libraries (phri_can, phri_protocols, phri_drivers, phri_emulators) reach no DDS,
  JSON, OpenCV, simulator, scenario layer or controller; the emulators never reach the drivers'
  logic (phri_drivers), nor the drivers the emulators: they meet only in the protocols.

  check_layers.py LINK_GRAPH.tsv SOURCE_DIR            exit 1 with one line per violation
  check_layers.py --self-test LINK_GRAPH.tsv SOURCE_DIR the checker fails on planted violations
"""
import os
import re
import sys

CONTROLLERS = {"phri_arm_control", "phri_force_sensing", "phri_base_control", "phri_supervisor"}
PARAMS = {"phri_arm_control_params", "phri_force_sensing_params", "phri_base_control_params", "phri_supervisor_params"}
PURE = CONTROLLERS | PARAMS | {"phri_kinematics", "phri_core_config"}
DDS = {"phri_core", "phri_msgs", "fastrtps", "fastcdr", "fastdds"}
SCENARIO = {"phri_scenario", "phri_scenario_schema"}
PERCEPTION = {"phri_camera", "phri_perception"}
DRIVERS = {"phri_can", "phri_protocols", "phri_drivers", "phri_emulators"}


def is_opencv(name):
    return name.startswith("opencv_") or name.startswith("OpenCV")


def is_json(name):
    return name.startswith("nlohmann_json")


def load(path):
    graph = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            parts = line.rstrip("\n").split("\t")
            if len(parts) != 6:
                continue
            name, kind, src_dir, sources, link, iface = parts
            deps = [d for d in (link.split(";") + iface.split(";")) if d]
            graph[name] = {"kind": kind, "dir": src_dir, "sources": [s for s in sources.split(";") if s],
                           "deps": sorted(set(deps))}
    return graph


def closure(graph, name):
    seen, todo = set(), list(graph[name]["deps"])
    while todo:
        d = todo.pop()
        if d in seen:
            continue
        seen.add(d)
        if d in graph:
            todo.extend(graph[d]["deps"])
    return seen


INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)
FORBIDDEN_INCLUDES = [("OpenCV", "opencv2/"), ("JSON", "nlohmann/"), ("DDS", "fastdds/"), ("DDS", "fastrtps/"),
                      ("DDS", "phri_msgs/"), ("DDS", "phri/core/dds.hpp"), ("DDS", "phri/core/process.hpp"),
                      ("the simulator", "phri/sim/"), ("the scenario layer", "phri/scenario/")]
COMPONENT_OF = {"phri_arm_control": "arm_control", "phri_force_sensing": "force_sensing",
                "phri_base_control": "base_control", "phri_supervisor": "supervisor"}


def include_violations(graph, name, root):
    """Includes of a pure library's sources and of its component's public headers."""
    t = graph[name]
    files = [os.path.join(t["dir"], s) if not os.path.isabs(s) else s for s in t["sources"]]
    inc_dir = os.path.join(t["dir"], "include")
    for base, _, names in os.walk(inc_dir):
        files += [os.path.join(base, n) for n in names if n.endswith((".hpp", ".h"))]
    own = COMPONENT_OF.get(name.replace("_params", ""))
    out = []
    for f in sorted(set(files)):
        if not f.endswith((".cpp", ".hpp", ".h")) or not os.path.exists(f):
            continue
        for inc in INCLUDE.findall(open(f, encoding="utf-8", errors="replace").read()):
            rel = os.path.relpath(f, root)
            for what, prefix in FORBIDDEN_INCLUDES:
                if inc.startswith(prefix):
                    out.append(f"{rel}: includes {inc} ({what}; {name} is a pure library)")
            for other in COMPONENT_OF.values():
                if other != own and inc.startswith(f"phri/{other}/"):
                    out.append(f"{rel}: includes {inc} (another controller; {name} is a pure library)")
    return out


def check(graph, root):
    v = []
    for name in sorted(graph):
        c = closure(graph, name)
        if name in PURE:
            for d in sorted(c):
                why = ("OpenCV" if is_opencv(d) else "JSON" if is_json(d) else "DDS" if d in DDS else
                       "the simulator" if d == "phri_sim" else "the scenario layer" if d in SCENARIO else
                       "another controller" if d in CONTROLLERS and d != name else None)
                if why:
                    v.append(f"{name} links {d} ({why}; a pure library)")
            if name in CONTROLLERS | PARAMS:
                v += include_violations(graph, name, root)
        if name == "phri_sim" or name == "phri_scenario_schema" or name == "phri-sim":
            for d in sorted(c & CONTROLLERS):
                v.append(f"{name} links {d} (a controller; the simulator and the schema never do)")
        if name in ("phri_sim", "phri_scenario_schema"):
            for d in sorted(c):
                if is_opencv(d) or is_json(d) or d in DDS:
                    v.append(f"{name} links {d} (models and the schema are pure)")
        if name in PERCEPTION:
            for d in sorted(c):
                why = ("JSON" if is_json(d) else "DDS" if d in DDS else
                       "the simulator" if d.startswith("phri_sim") else "the scenario layer" if d in SCENARIO else
                       "a controller" if d in CONTROLLERS | PARAMS else None)
                if why:
                    v.append(f"{name} links {d} ({why}; perception is pure of it)")
        if name in DRIVERS:
            for d in sorted(c):
                why = ("OpenCV" if is_opencv(d) else "JSON" if is_json(d) else "DDS" if d in DDS else
                       "the simulator" if d.startswith("phri_sim") else "the scenario layer" if d in SCENARIO else
                       "a controller" if d in CONTROLLERS | PARAMS else None)
                if why:
                    v.append(f"{name} links {d} ({why}; the drivers' libraries are pure of it)")
        if name == "phri_emulators" and "phri_drivers" in c:
            v.append("phri_emulators links phri_drivers (an emulator never uses the driver it tests)")
        if name == "phri_drivers" and "phri_emulators" in c:
            v.append("phri_drivers links phri_emulators (a driver never reaches its emulator)")
        if name == "phri_sim_camera" and "phri_perception" in c:
            v.append("phri_sim_camera links phri_perception (the renderer never uses the pipeline it tests)")
        if name in SCENARIO:
            for d in sorted(c & DDS):
                v.append(f"{name} links {d} (DDS; only processes do)")
        if name == "phri-sim" and "phri_scenario" in c:
            v.append("phri-sim links phri_scenario (the offline runners and their controllers)")
        if graph[name]["kind"] != "EXECUTABLE" and name not in ("phri_core", "phri_msgs"):
            for d in sorted(c & {"phri_core", "phri_msgs"}):
                v.append(f"{name} links {d} (the DDS layer: only executables do)")
    return v


def self_test(graph, root):
    """Each planted violation must be reported; the real graph must not be touched."""
    import copy
    cases = {
        "controller links OpenCV": ("phri_arm_control", "opencv_core"),
        "controller links JSON": ("phri_base_control", "nlohmann_json::nlohmann_json"),
        "controller links the simulator": ("phri_force_sensing", "phri_sim"),
        "controller links DDS": ("phri_arm_control", "phri_core"),
        "controller links another controller": ("phri_base_control", "phri_arm_control"),
        "simulator links a controller": ("phri_sim", "phri_arm_control"),
        "phri-sim links the runners": ("phri-sim", "phri_scenario"),
        "scenario layer links DDS": ("phri_scenario", "phri_msgs"),
        "perception links the simulator": ("phri_perception", "phri_sim_camera"),
        "perception links DDS": ("phri_camera", "phri_msgs"),
        "the renderer links the pipeline": ("phri_sim_camera", "phri_perception"),
        "a driver links DDS": ("phri_drivers", "phri_core"),
        "the emulator links the driver": ("phri_emulators", "phri_drivers"),
    }
    bad = 0
    for what, (target, dep) in cases.items():
        g = copy.deepcopy(graph)
        if target not in g:
            print(f"self-test {what}: no target {target} in the graph")
            bad += 1
            continue
        g[target]["deps"].append(dep)
        if not any(target in line and dep in line for line in check(g, root)):
            print(f"self-test {what}: not reported")
            bad += 1
    print(f"{len(cases) - bad} passed, {bad} failed")
    return 1 if bad else 0


def main(argv):
    if len(argv) >= 1 and argv[0] == "--self-test":
        return self_test(load(argv[1]), argv[2])
    graph = load(argv[0])
    missing = sorted((PURE | {"phri_sim", "phri-sim", "phri_sim_camera"} | SCENARIO | PERCEPTION | DRIVERS) - set(graph))
    if missing:
        print(f"check_layers: expected targets {', '.join(missing)} in {argv[0]}")
        return 1
    v = check(graph, argv[1])
    for line in v:
        print(line)
    print(f"check_layers: {len(graph)} targets, {len(v)} violation(s) of the layer rule")
    return 1 if v else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
