// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The module's own operator new and delete: its large arrays on transparent
// huge pages and from mmap, as in topo_simplify (see the header). The
// module exports nothing but PyInit__core (exports.map), so these replace
// the allocation functions for the module's code only, never for the
// interpreter or other extensions; memory that crosses to libstdc++'s own
// functions stays compatible, as both sides are malloc and free.
// TOPOSIMP_HUGE_PAGES=0 in the environment switches the advice off.

#include <CGAL/Topological_simplification/huge_page_allocation.h>
