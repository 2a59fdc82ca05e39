{width: 64, height: 48, fx: 50, fy: 50.5, cx: 31.5, cy: 23.5}
