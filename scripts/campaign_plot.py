#!/usr/bin/python3
"""Plots of a campaign folder (pmvs campaign / campaign-merge): DIR/success_vs_displacement.png.

Left: success rate per shell (Wilson 95 % bars) against the shell's displacement magnitude, one
line per law (and variant). Right: every run's final translation error against its initial |dT|.
The plotting is scripts/pmvs_report/campaign.py.
Usage: /usr/bin/python3 scripts/campaign_plot.py DIR
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from pmvs_report import campaign  # noqa: E402


def main(argv):
    if len(argv) != 2:
        print("usage: campaign_plot.py DIR", file=sys.stderr)
        return 2
    print(campaign.write_campaign_plots(argv[1]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
