/*
 * malloc_conf.cpp: jemalloc's options, compiled into the executables that render (icrender,
 * icrender-lockstep, icrender-raylimit) when they link jemalloc (ICRENDER_JEMALLOC).
 *   thp:always          every heap mapping asks for transparent huge pages (MADV_HUGEPAGE). The
 *                       usual kernel setting gives huge pages only where asked (THP "madvise"),
 *                       and each fresh 4 KiB page costs a fault: loading a large OBJ makes tens
 *                       of thousands of them.
 *   metadata_thp:auto   jemalloc's own metadata too, once it is large.
 * MALLOC_CONF in the environment is read after these and overrides them.
 */
extern "C" {
// jemalloc looks this weak symbol up when it starts; `used` keeps the otherwise unreferenced
// definition in the link.
__attribute__((used, visibility("default"))) const char* malloc_conf = "thp:always,metadata_thp:auto";
}
