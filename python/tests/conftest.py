# Copyright (c) 2026 The Topological_simplification authors.
# SPDX-License-Identifier: GPL-3.0-or-later
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))  # oracles.py
