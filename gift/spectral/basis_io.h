// A Laplace–Beltrami basis on disk, so a demo object's basis is computed once
// and stored with its skill.
//
// Binary, little-endian (the host's), layout:
//   char[8]  magic "GIFTLBB\0"      uint32 version (1)
//   int64    nV, k                   float64 area
//   uint64   name length, then the name bytes
//   float64  eigenvalues[k], mass[nV], eigenvectors[nV*k] (column-major)
//   uint64   FNV-1a hash of every byte before it
#pragma once

#include <string>

#include "gift/spectral/eigenbasis.h"

namespace gift {

// Throws InputError if the file cannot be written.
void save_laplace_basis(const LaplaceBasis& basis, const std::string& path);

// Throws InputError naming the file: not a basis file, wrong version,
// truncated, corrupt (hash), or (expected_vertices >= 0) a vertex count
// different from the mesh it is meant for.
LaplaceBasis load_laplace_basis(const std::string& path, int expected_vertices = -1);

}  // namespace gift
