"""pvpython test of the plugin's feature filters: Feature Distance Field on the
fandisk's SOLT (arrays, the polylines port, defaults, both detection methods) and Blue
Noise Resampler with Feature Aware on (samples on the creases, exact count, both methods).

    pvpython TestPluginFeatures.py PLUGIN.so DATA_DIR
"""
import os
import sys

from paraview.simple import LoadPlugin, PLYReader, servermanager

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

reader = PLYReader(FileNames=[os.path.join(data, "fandisk.ply")])
solt = SOLTSurface(Input=reader)
features = FeatureDistanceField(Input=solt)
for name, value in {"FeatureAngle": 30.0, "MinimumMultiplicity": 2, "ComputeDistance": 1}.items():
    got = features.GetPropertyValue(name)
    check(got == value, "default %s = %r (got %r)" % (name, value, got))
features.UpdatePipeline()
out = servermanager.Fetch(features)
pd = out.GetPointData()
for name in ("FeatureScore", "IsFeature", "FeatureDistance"):
    check(pd.GetArray(name) is not None, "point array %s" % name)
flags = pd.GetArray("IsFeature")
count = sum(1 for i in range(flags.GetNumberOfTuples()) if flags.GetValue(i))
# The fandisk has 712 vertices on creases sharper than 30 degrees.
check(650 <= count <= 800, "about 712 feature points (got %d)" % count)
distance = pd.GetArray("FeatureDistance")
check(distance.GetRange()[0] == 0.0 and distance.GetRange()[1] > 0.0,
      "FeatureDistance from 0 upwards (range %r)" % (distance.GetRange(),))
features.UpdatePipeline()
polylines = servermanager.Fetch(features, idx=1)
check(polylines.GetNumberOfLines() > 10, "polylines on port 1 (%d)" % polylines.GetNumberOfLines())
check(features.DetectionMethod == "Triangle Normals",
      "default DetectionMethod Triangle Normals (got %r)" % features.DetectionMethod)
features.DetectionMethod = "Plane Pairs"
features.UpdatePipeline()
flags = servermanager.Fetch(features).GetPointData().GetArray("IsFeature")
planes = sum(1 for i in range(flags.GetNumberOfTuples()) if flags.GetValue(i))
# Plane pairs on the fandisk's vertex cloud (a CAD mesh, not its best case): 836 measured.
check(500 <= planes <= 1200 and planes != count,
      "Plane Pairs: another detection, about 836 feature points (got %d)" % planes)

resampler = BlueNoiseResampler(Input=solt, SamplingMode="Blue Noise (Target Count)",
                               TargetNumberOfPoints=3000, FeatureAware=1, Seed=1)
for name, value in {"FeatureAngle": 30.0, "FeatureDensityFactor": 2.0, "FeatureBandWidth": 2.0}.items():
    got = resampler.GetPropertyValue(name)
    check(got == value, "default %s = %r (got %r)" % (name, value, got))
resampler.UpdatePipeline()
samples = servermanager.Fetch(resampler)
check(samples.GetNumberOfPoints() == 3000, "exactly 3000 points (got %d)" % samples.GetNumberOfPoints())
flag = samples.GetPointData().GetArray("IsFeatureSample")
check(flag is not None, "IsFeatureSample array")
if flag is not None:
    on = sum(1 for i in range(flag.GetNumberOfTuples()) if flag.GetValue(i))
    check(on > 100, "samples placed on the creases (%d)" % on)

check(resampler.FeatureDetectionMethod == "Triangle Normals",
      "default FeatureDetectionMethod Triangle Normals (got %r)" % resampler.FeatureDetectionMethod)
resampler.FeatureDetectionMethod = "Plane Pairs"
resampler.UpdatePipeline()
samples = servermanager.Fetch(resampler)
check(samples.GetNumberOfPoints() == 3000,
      "Plane Pairs: exactly 3000 points (got %d)" % samples.GetNumberOfPoints())

finish()
