# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of spheroidFoam (LICENSE: GNU GPL v3 or later).
"""The modules of bin/spheroidChannelFromCAD: dictionary (channelDict,
errors), surface (triangle-soup geometry), cad (gmsh: import, patches,
size field, mesh), foam (gmshToFoam, checks, 0/ files)."""
