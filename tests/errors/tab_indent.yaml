name: t
states:
	- x1
