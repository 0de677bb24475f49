// An empty file: the object library that builds a shared precompiled header
// needs one source (cmake/precompiled_headers.cmake).
