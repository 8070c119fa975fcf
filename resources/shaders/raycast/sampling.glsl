// raycast.frag, sampling: The volume's value at a texture coordinate, and which values count as finite.

float volumeAt(vec3 tc) {
#if PAGED
  return pagedAt(tc);
#elif BRICKED
  return brickedAt(tc);
#elif EXACT_FILTERING
  return exactTrilinear(tc);
#else
  return texture(uVolume, tc).r;
#endif
}

// NaN and infinite values (float volumes; any sample whose cell holds one) are transparent:
// they must not poison the ray. Integer voxels are always finite: the test is left out, which
// saves 7% of a frame on llvmpipe (Marschner-Lobb band TF, skipping off).
bool finite(float v) {
#if FLOAT_VOLUME
  return !isnan(v) && !isinf(v);
#else
  return true;
#endif
}
