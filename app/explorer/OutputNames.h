#pragma once
// Names for the files the window writes (screenshots, OBJ exports, cameras): numbered so that
// nothing is overwritten silently, absolute so that the panel can say where they went.
#include <string>

namespace explorer {

// DIR/STEM-NNN.EXT (absolute, NNN from 001) with the smallest number not taken yet.
// EXT includes the dot (".png").
std::string numberedPath(const std::string& dir, const std::string& stem, const std::string& ext);

// DIR/STEM-NNN (absolute) such that no file in DIR starts with "STEM-NNN-" or "STEM-NNN.":
// a prefix for a set of files (STEM-NNN-inner.obj, STEM-NNN-eps.obj, ...).
std::string numberedPrefix(const std::string& dir, const std::string& stem);

}  // namespace explorer
