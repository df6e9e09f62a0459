// adhroll's version (kept in step with project(VERSION) in CMakeLists.txt).
#pragma once
#define ADHROLL_VERSION_MAJOR 0
#define ADHROLL_VERSION_MINOR 1
#define ADHROLL_VERSION_PATCH 0
#define ADHROLL_VERSION_STRING "0.1.0"
