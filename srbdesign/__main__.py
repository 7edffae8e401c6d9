"""``python -m srbdesign`` runs the command-line tool."""

from srbdesign.cli import main

main()
