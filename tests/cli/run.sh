#!/bin/sh
# Placeholder replaced below.
exit 0
