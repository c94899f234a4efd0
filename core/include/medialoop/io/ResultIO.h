#pragma once
// Files the pipeline writes: sphere tables, MA soups (OBJ and the .ma medial-mesh format of
// Q-MAT and other MAT tools), eps-samples. Every writer is atomic (temp file + rename).
#include "medialoop/sampling/EpsSampling.h"
#include "medialoop/medial/MedialAxis.h"

#include <string>

namespace medialoop {

// Header patch,u,v,fx,fy,fz,nx,ny,nz,cx,cy,cz,r,tpatch,tu,tv,tx,ty,tz,status
void writeSpheresCsv(const std::string& path, const Tessellation& foot, const std::vector<MedialSphere>& spheres);

// The soup's triangles over its bounded medial points (points of unbounded spheres are
// written too, so indices stay those of the foot points, but no triangle uses them).
void writeSoupObj(const std::string& path, const MedialSoup& soup);

// "nv ne nf", then "v x y z r", "e i j", "f i j k".
void writeSoupMa(const std::string& path, const MedialSoup& soup);

// Sphere meshes (icospheres) for COUNT bounded spheres spread evenly over the list (all of
// them if fewer). Returns how many were written; with none, no file is written at all.
int writeSphereMeshes(const std::string& path, const std::vector<MedialSphere>& spheres, int count);

// eps mesh coloured by depth; points CSV patch,u,v,x,y,z,depth,lfs; depth sidecar.
void writeEpsMesh(const std::string& path, const EpsSampling& eps);
void writeEpsPoints(const std::string& path, const EpsSampling& eps);
void writeEpsDepthCsv(const std::string& path, const EpsSampling& eps);

}  // namespace medialoop
