import matplotlib.pyplot as plt
import numpy as np

import tracksteer as ts

m = ts.Model.from_scene("scenes/m113_redwood_7b.toml")
radii = np.linspace(8.0, 60.0, 14)  # radius of the CG path, m
limits = m.limit(radius=radii)  # one speed-limit search per radius
speed = [row["speed_limit"] for row in limits]  # m/s

fig, ax = plt.subplots(figsize=(7, 4))
ax.plot(radii, speed, "o-")
for r, v, row in zip(radii, speed, limits):
    ax.annotate(row["governing"], (r, v), fontsize=7, rotation=30)
ax.set_xlabel("radius of the CG path (m)")
ax.set_ylabel("speed limit (m/s)")
ax.set_title(m.name)
fig.savefig("limit_curve.png", dpi=120, bbox_inches="tight")
