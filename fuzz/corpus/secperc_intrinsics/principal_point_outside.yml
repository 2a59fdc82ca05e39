width: 640
height: 480
fx: 500
fy: 500
cx: 900
cy: 200
