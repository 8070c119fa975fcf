#version 450 core
// Emission-absorption ray caster (docs/contract.md §1). Each fragment marches the ray of its pixel through
// the box [-extent/2, extent/2]. Segment k covers [t0 + k dt, t0 + (k+1) dt]; its sample is taken at
// the midpoint (or a jittered offset); the last, partial segment of fraction f is composited with
// opacity 1 - (1 - A)^f, so a homogeneous box renders exactly at any step. The TF table holds
// (C, A) per entry, baked on the CPU with opacity correction and association already applied.
//
// The switches are compile-time defines (the RayCaster builds one program per combination it
// meets): software rasterisers such as llvmpipe execute both sides of a uniform branch under a
// mask, and even GPUs keep registers for code they never run. Defines, each 0 or 1:
// EXACT_FILTERING, SHADING, BACK_TO_FRONT, EARLY_TERMINATION, JITTER, MIP, ASSOCIATED, ORTHO,
// COUNT_SAMPLES, SKIPPING, LONG_RAYS, CEILING (tfstudio bench --ceiling: samples only),
// BRICKED (the volume lies in bricks across ATLASES textures: bricks.h), PREINTEGRATED (each
// segment classified by its front and back values through uPreTable; see below), FLOAT_VOLUME
// (float voxels: samples may be NaN or infinite, and finite() tests them), CROP_INVERSE (the crop
// box is cut out of the box: two spans per ray), LABELS (a label map classifies with the TF:
// docs/contract.md §9, classification.glsl), LABEL_FACTORS (with labels: some opacity factor m lies
// strictly between 0 and 1).
//
// This file is assembled from the chunks in resources/shaders/raycast/ when it is embedded
// (cmake/assemble_shader.cmake). Each chunk starts with #line 1 N: a compiler message "N:L"
// points at line L of chunk N, in the order of RAYCAST_CHUNKS in renderer/CMakeLists.txt.
