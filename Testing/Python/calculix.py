"""Reading the CalculiX decks afm-mesh writes, running ccx, and reading its printed results.

Only what the solver tests need: nodes, elements by ELSET, node sets, element-face surfaces
(*SURFACE, TYPE=ELEMENT), and the `*NODE PRINT` tables of the .dat file.
"""
import os
import re
import shutil
import subprocess

import numpy as np

# CalculiX's faces of C3D4 / C3D10 (1-based local nodes): corners, then the mid-nodes of the
# face's edges (corner k to corner k + 1) for 10-node elements.
TET_FACES = {1: ((1, 2, 3), (5, 6, 7)), 2: ((1, 4, 2), (8, 9, 5)),
             3: ((2, 4, 3), (9, 10, 6)), 4: ((3, 4, 1), (10, 8, 7))}


class Deck:
    """The mesh of an .inp file: nodes[id] = xyz, elements[id] = node ids, elsets, nsets,
    surfaces[name] = [(element, face)]."""

    def __init__(self, path):
        self.nodes, self.elements, self.element_type = {}, {}, {}
        self.elsets, self.nsets, self.surfaces = {}, {}, {}
        keyword, target, pending = None, None, []
        with open(path) as f:
            for raw in f:
                line = raw.strip()
                if not line or line.startswith("**"):
                    continue
                if line.startswith("*"):
                    keyword, options = self._keyword(line)
                    if keyword == "ELEMENT":
                        target = (options["TYPE"], options.get("ELSET"))
                        if target[1]:
                            self.elsets.setdefault(target[1], [])
                    elif keyword == "NSET":
                        target = self.nsets.setdefault(options["NSET"], [])
                    elif keyword == "ELSET":
                        target = self.elsets.setdefault(options["ELSET"], [])
                    elif keyword == "SURFACE":
                        target = self.surfaces.setdefault(options["NAME"], [])
                    continue
                values = [v.strip() for v in line.split(",") if v.strip()]
                if keyword == "NODE":
                    self.nodes[int(values[0])] = np.array([float(v) for v in values[1:4]])
                elif keyword == "ELEMENT":
                    # An element's node list may continue on the next line (C3D10: 11 values).
                    pending += [int(v) for v in values]
                    per_element = 1 + (10 if target[0].upper() == "C3D10" else 4)
                    if len(pending) >= per_element:
                        eid = pending[0]
                        self.elements[eid] = pending[1:per_element]
                        self.element_type[eid] = target[0].upper()
                        if target[1]:
                            self.elsets[target[1]].append(eid)
                        pending = []
                elif keyword in ("NSET", "ELSET"):
                    target.extend(int(v) for v in values)
                elif keyword == "SURFACE":
                    target.append((int(values[0]), int(values[1].upper().lstrip("S"))))

    @staticmethod
    def _keyword(line):
        parts = [p.strip() for p in line[1:].split(",")]
        options = {}
        for p in parts[1:]:
            if "=" in p:
                k, v = p.split("=", 1)
                options[k.strip().upper()] = v.strip()
        return parts[0].upper(), options

    def face_triangles(self, surface):
        """(corner ids, mid-node ids or ()) of every element face of `surface`."""
        out = []
        for eid, face in self.surfaces[surface]:
            corners, mids = TET_FACES[face]
            nodes = self.elements[eid]
            out.append((tuple(nodes[k - 1] for k in corners),
                        tuple(nodes[k - 1] for k in mids) if len(nodes) == 10 else ()))
        return out

    def face_ids(self):
        """The k of every FACE_<k> node set."""
        return sorted(int(m.group(1)) for n in self.nsets
                      for m in [re.match(r"FACE_(\d+)$", n, re.I)] if m)

    def face_where(self, predicate):
        """The one FACE_<k> whose nodes all satisfy predicate(xyz)."""
        found = [k for k in self.face_ids()
                 if all(predicate(self.nodes[n]) for n in self.nsets["FACE_%d" % k])]
        if len(found) != 1:
            raise RuntimeError("expected one face, found %s" % found)
        return found[0]

    def consistent_loads(self, surface, traction):
        """Nodal forces of a uniform traction (vector) on the flat faces of `surface`: the
        corners get a third of the force of a 3-node triangle each; of a 6-node triangle,
        the mid-nodes a third each and the corners nothing."""
        forces = {}
        for corners, mids in self.face_triangles(surface):
            p = [self.nodes[n] for n in corners]
            area = 0.5 * np.linalg.norm(np.cross(p[1] - p[0], p[2] - p[0]))
            for n in (mids or corners):
                forces[n] = forces.get(n, 0) + area * np.asarray(traction) / 3.0
        return forces

    def face_mean(self, surface, values):
        """The area-weighted mean over the flat faces of `surface` of the nodal `values`
        (exact for the element's own interpolation, with the load weights above)."""
        total, area_sum = 0.0, 0.0
        for corners, mids in self.face_triangles(surface):
            p = [self.nodes[n] for n in corners]
            area = 0.5 * np.linalg.norm(np.cross(p[1] - p[0], p[2] - p[0]))
            total += area * np.mean([values[n] for n in (mids or corners)], axis=0)
            area_sum += area
        return total / area_sum


def run(directory, job, timeout=600):
    """Runs ccx on <directory>/<job>.inp; returns (ok, output)."""
    env = dict(os.environ, OMP_NUM_THREADS="1")
    result = subprocess.run(["ccx", "-i", job], cwd=directory, env=env, capture_output=True,
                            text=True, timeout=timeout)
    output = result.stdout + result.stderr
    ok = result.returncode == 0 and "*ERROR" not in output and \
        os.path.exists(os.path.join(directory, job + ".dat"))
    return ok, output


def available():
    return shutil.which("ccx") is not None


def printed_displacements(dat_path):
    """{node: (ux, uy, uz)} from the `*NODE PRINT ... U` tables of a .dat file."""
    values, reading = {}, False
    with open(dat_path) as f:
        for line in f:
            if line.strip().startswith("displacements"):
                reading = True
                continue
            fields = line.split()
            if reading and len(fields) == 4:
                values[int(fields[0])] = np.array([float(v) for v in fields[1:]])
            elif reading and fields:
                reading = False
    return values
