# @package _global_
# Each preset's own size, for one small machine (the preset's instances, time_limit and grid).
scale: small
