"""CPU-heavy request work off the event loop, in worker processes under time bounds."""
