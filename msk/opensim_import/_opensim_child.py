"""Run by :mod:`msk.opensim_import.compare` in its own interpreter (OpenSim's bundled casadi clashes with the
casadi wheel in one process): reads a JSON job on stdin, writes OpenSim's muscle lengths, moment arms and marker
positions as JSON on stdout. Imports nothing of msk."""

import json
import sys


def main() -> None:
    import opensim as osim

    osim.Logger.setLevelString("error")
    job = json.load(sys.stdin)
    model = osim.Model(job["osim"])
    state = model.initSystem()
    coords = model.getCoordinateSet()
    for i in range(coords.getSize()):
        if coords.get(i).getLocked(state):
            coords.get(i).setLocked(state, False)
    muscles = model.getMuscles()
    markers = model.getMarkerSet()
    out = {"lengths": [], "arms": [], "markers": []}
    for pose, crossing in zip(job["poses"], job["crossing"]):
        for name, value in pose.items():
            coords.get(name).setValue(state, value, False)
        model.realizePosition(state)
        out["lengths"].append([muscles.get(m).getLength(state) for m in job["muscles"]])
        row = {}
        for cname, names in crossing.items():
            c = coords.get(cname)
            row[cname] = [muscles.get(m).computeMomentArm(state, c) for m in names]
        out["arms"].append(row)
        pts = []
        for k in range(markers.getSize()):
            p = markers.get(k).getLocationInGround(state)
            pts.append([p.get(0), p.get(1), p.get(2)])
        out["markers"].append(pts)
    out["marker_names"] = [markers.get(k).getName() for k in range(markers.getSize())]
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
