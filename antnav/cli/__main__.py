"""``python -m antnav.cli``: the console script."""

import sys

from antnav.cli import main

sys.exit(main())
