# pvbatch script: the pictures of README.md, headless (validation/renderDevice)
#   doc/mesh.png   the walls of the STEP's mesh (surface with edges), seen
#                  from above and aslant, the inlet red, the outlet blue
#   doc/flow.png   |U| of the bare flow on the mid-plane z = 0, with the
#                  spheroid's last shell (VTK/) if the coupled run wrote one
# Usage: pvbatch validation/renderDevice.py <case>
import glob
import os
import sys

from paraview.simple import (
    ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar,
    OpenDataFile, OpenFOAMReader, Render, SaveScreenshot, Show, Hide, Slice,
    UpdatePipeline)

case = os.path.abspath(sys.argv[1])
doc = os.path.join(case, 'doc')
os.makedirs(doc, exist_ok=True)

view = GetActiveViewOrCreate('RenderView')
view.ViewSize = [1400, 1000]
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 1
try:
    view.UseColorPaletteForBackground = 0   # ParaView >= 5.10
except AttributeError:
    pass


def patch(name, colour, edges):
    r = OpenFOAMReader(FileName=os.path.join(case, 'case.foam'))
    r.MeshRegions = ['patch/' + name] if name != 'walls' else ['patch/walls']
    r.CellArrays = []
    d = Show(r, view)
    d.SetRepresentationType('Surface With Edges' if edges else 'Surface')
    d.ColorArrayName = ['POINTS', '']
    d.DiffuseColor = colour
    d.EdgeColor = [0.2, 0.2, 0.2]
    return r, d


shown = [patch('walls', [0.85, 0.85, 0.9], True), patch('inlet', [0.85, 0.2, 0.2], False),
         patch('outlet', [0.2, 0.3, 0.85], False)]
view.CameraPosition = [-1.5e-3, -3.0e-3, 4.0e-3]
view.CameraFocalPoint = [1.3e-3, 1.0e-3, 0]
view.CameraViewUp = [0, 0, 1]
view.CameraParallelProjection = 0
view.ResetCamera()
Render(view)
SaveScreenshot(os.path.join(doc, 'mesh.png'), view, ImageResolution=[1400, 1000])
print('renderDevice: doc/mesh.png')
for r, d in shown:
    Hide(r, view)

flowCase = os.path.join(case, 'bareFlow')
foam = OpenFOAMReader(FileName=os.path.join(flowCase, 'case.foam'))
foam.MeshRegions = ['internalMesh']
foam.CellArrays = ['U']
foam.UpdatePipelineInformation()
tEnd = foam.TimestepValues[-1] if foam.TimestepValues else 0
cut = Slice(Input=foam)
cut.SliceType = 'Plane'
cut.SliceType.Origin = [0, 0, 0]
cut.SliceType.Normal = [0, 0, 1]
view.ViewTime = tEnd
UpdatePipeline(time=tEnd, proxy=cut)
d = Show(cut, view)
ColorBy(d, ('POINTS', 'U', 'Magnitude'))
lut = GetColorTransferFunction('U')
lut.ApplyPreset('Viridis (matplotlib)', True)
d.RescaleTransferFunctionToDataRange(False, True)
d.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title = '|U| [m/s], bare flow, z = 0'
bar.ComponentTitle = ''
bar.TitleColor = [0, 0, 0]
bar.LabelColor = [0, 0, 0]
shells = sorted(glob.glob(os.path.join(case, 'VTK', 'spheroid_*.vtp')),
                key=lambda f: float(os.path.basename(f)[9:-4]) if os.path.basename(f)[9:-4]
                .replace('.', '', 1).replace('e-', '', 1).isdigit() else 0)
if shells:
    s = Show(OpenDataFile(shells[-1]), view)
    s.ColorArrayName = ['POINTS', '']
    s.DiffuseColor = [0.84, 0.15, 0.16]
view.CameraPosition = [1.3e-3, 1.0e-3, 1e-2]
view.CameraFocalPoint = [1.3e-3, 1.0e-3, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 1.5e-3
Render(view)
SaveScreenshot(os.path.join(doc, 'flow.png'), view, ImageResolution=[1400, 1000])
print('renderDevice: doc/flow.png (t = %g s%s)' % (tEnd, ', shell ' + os.path.basename(shells[-1])
                                                 if shells else ''))
