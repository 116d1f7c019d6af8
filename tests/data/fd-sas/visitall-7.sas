begin_version
3
end_version
begin_metric
0
end_metric
90
begin_variable
var0
-1
2
Atom occupied(c0-6)
NegatedAtom occupied(c0-6)
end_variable
begin_variable
var1
-1
2
Atom occupied(c0-0)
NegatedAtom occupied(c0-0)
end_variable
begin_variable
var2
-1
2
Atom occupied(c0-4)
NegatedAtom occupied(c0-4)
end_variable
begin_variable
var3
-1
2
Atom occupied(c3-6)
NegatedAtom occupied(c3-6)
end_variable
begin_variable
var4
-1
2
Atom occupied(c4-5)
NegatedAtom occupied(c4-5)
end_variable
begin_variable
var5
-1
2
Atom occupied(c6-0)
NegatedAtom occupied(c6-0)
end_variable
begin_variable
var6
-1
2
Atom occupied(c6-5)
NegatedAtom occupied(c6-5)
end_variable
begin_variable
var7
-1
2
Atom occupied(c3-4)
NegatedAtom occupied(c3-4)
end_variable
begin_variable
var8
-1
2
Atom occupied(c5-6)
NegatedAtom occupied(c5-6)
end_variable
begin_variable
var9
-1
2
Atom occupied(c4-6)
NegatedAtom occupied(c4-6)
end_variable
begin_variable
var10
-1
2
Atom occupied(c1-6)
NegatedAtom occupied(c1-6)
end_variable
begin_variable
var11
-1
2
Atom occupied(c2-6)
NegatedAtom occupied(c2-6)
end_variable
begin_variable
var12
-1
2
Atom occupied(c0-1)
NegatedAtom occupied(c0-1)
end_variable
begin_variable
var13
-1
2
Atom occupied(c1-0)
NegatedAtom occupied(c1-0)
end_variable
begin_variable
var14
-1
2
Atom occupied(c0-3)
NegatedAtom occupied(c0-3)
end_variable
begin_variable
var15
-1
2
Atom occupied(c0-2)
NegatedAtom occupied(c0-2)
end_variable
begin_variable
var16
-1
2
Atom occupied(c5-0)
NegatedAtom occupied(c5-0)
end_variable
begin_variable
var17
-1
2
Atom occupied(c6-1)
NegatedAtom occupied(c6-1)
end_variable
begin_variable
var18
-1
2
Atom occupied(c6-4)
NegatedAtom occupied(c6-4)
end_variable
begin_variable
var19
-1
2
Atom occupied(c1-5)
NegatedAtom occupied(c1-5)
end_variable
begin_variable
var20
-1
2
Atom occupied(c2-5)
NegatedAtom occupied(c2-5)
end_variable
begin_variable
var21
-1
2
Atom occupied(c2-0)
NegatedAtom occupied(c2-0)
end_variable
begin_variable
var22
-1
2
Atom occupied(c4-0)
NegatedAtom occupied(c4-0)
end_variable
begin_variable
var23
-1
2
Atom occupied(c3-0)
NegatedAtom occupied(c3-0)
end_variable
begin_variable
var24
-1
2
Atom occupied(c6-2)
NegatedAtom occupied(c6-2)
end_variable
begin_variable
var25
-1
2
Atom occupied(c6-3)
NegatedAtom occupied(c6-3)
end_variable
begin_variable
var26
-1
2
Atom occupied(c5-4)
NegatedAtom occupied(c5-4)
end_variable
begin_variable
var27
-1
2
Atom occupied(c5-5)
NegatedAtom occupied(c5-5)
end_variable
begin_variable
var28
-1
2
Atom occupied(c4-3)
NegatedAtom occupied(c4-3)
end_variable
begin_variable
var29
-1
2
Atom occupied(c5-3)
NegatedAtom occupied(c5-3)
end_variable
begin_variable
var30
-1
2
Atom occupied(c1-1)
NegatedAtom occupied(c1-1)
end_variable
begin_variable
var31
-1
2
Atom occupied(c5-1)
NegatedAtom occupied(c5-1)
end_variable
begin_variable
var32
-1
2
Atom occupied(c5-2)
NegatedAtom occupied(c5-2)
end_variable
begin_variable
var33
-1
2
Atom occupied(c1-4)
NegatedAtom occupied(c1-4)
end_variable
begin_variable
var34
-1
2
Atom occupied(c2-4)
NegatedAtom occupied(c2-4)
end_variable
begin_variable
var35
-1
2
Atom occupied(c3-3)
NegatedAtom occupied(c3-3)
end_variable
begin_variable
var36
-1
2
Atom occupied(c1-2)
NegatedAtom occupied(c1-2)
end_variable
begin_variable
var37
-1
2
Atom occupied(c1-3)
NegatedAtom occupied(c1-3)
end_variable
begin_variable
var38
-1
2
Atom occupied(c2-3)
NegatedAtom occupied(c2-3)
end_variable
begin_variable
var39
-1
2
Atom occupied(c2-1)
NegatedAtom occupied(c2-1)
end_variable
begin_variable
var40
-1
2
Atom occupied(c2-2)
NegatedAtom occupied(c2-2)
end_variable
begin_variable
var41
-1
45
Atom at(r0, c0-0)
Atom at(r0, c0-1)
Atom at(r0, c0-2)
Atom at(r0, c0-3)
Atom at(r0, c0-4)
Atom at(r0, c0-6)
Atom at(r0, c1-0)
Atom at(r0, c1-1)
Atom at(r0, c1-2)
Atom at(r0, c1-3)
Atom at(r0, c1-4)
Atom at(r0, c1-5)
Atom at(r0, c1-6)
Atom at(r0, c2-0)
Atom at(r0, c2-1)
Atom at(r0, c2-2)
Atom at(r0, c2-3)
Atom at(r0, c2-4)
Atom at(r0, c2-5)
Atom at(r0, c2-6)
Atom at(r0, c3-0)
Atom at(r0, c3-1)
Atom at(r0, c3-2)
Atom at(r0, c3-3)
Atom at(r0, c3-4)
Atom at(r0, c3-6)
Atom at(r0, c4-0)
Atom at(r0, c4-1)
Atom at(r0, c4-2)
Atom at(r0, c4-3)
Atom at(r0, c4-5)
Atom at(r0, c4-6)
Atom at(r0, c5-0)
Atom at(r0, c5-1)
Atom at(r0, c5-2)
Atom at(r0, c5-3)
Atom at(r0, c5-4)
Atom at(r0, c5-5)
Atom at(r0, c5-6)
Atom at(r0, c6-0)
Atom at(r0, c6-1)
Atom at(r0, c6-2)
Atom at(r0, c6-3)
Atom at(r0, c6-4)
Atom at(r0, c6-5)
end_variable
begin_variable
var42
-1
2
Atom occupied(c3-1)
NegatedAtom occupied(c3-1)
end_variable
begin_variable
var43
-1
2
Atom occupied(c3-2)
NegatedAtom occupied(c3-2)
end_variable
begin_variable
var44
-1
45
Atom at(r1, c0-0)
Atom at(r1, c0-1)
Atom at(r1, c0-2)
Atom at(r1, c0-3)
Atom at(r1, c0-4)
Atom at(r1, c0-6)
Atom at(r1, c1-0)
Atom at(r1, c1-1)
Atom at(r1, c1-2)
Atom at(r1, c1-3)
Atom at(r1, c1-4)
Atom at(r1, c1-5)
Atom at(r1, c1-6)
Atom at(r1, c2-0)
Atom at(r1, c2-1)
Atom at(r1, c2-2)
Atom at(r1, c2-3)
Atom at(r1, c2-4)
Atom at(r1, c2-5)
Atom at(r1, c2-6)
Atom at(r1, c3-0)
Atom at(r1, c3-1)
Atom at(r1, c3-2)
Atom at(r1, c3-3)
Atom at(r1, c3-4)
Atom at(r1, c3-6)
Atom at(r1, c4-0)
Atom at(r1, c4-1)
Atom at(r1, c4-2)
Atom at(r1, c4-3)
Atom at(r1, c4-5)
Atom at(r1, c4-6)
Atom at(r1, c5-0)
Atom at(r1, c5-1)
Atom at(r1, c5-2)
Atom at(r1, c5-3)
Atom at(r1, c5-4)
Atom at(r1, c5-5)
Atom at(r1, c5-6)
Atom at(r1, c6-0)
Atom at(r1, c6-1)
Atom at(r1, c6-2)
Atom at(r1, c6-3)
Atom at(r1, c6-4)
Atom at(r1, c6-5)
end_variable
begin_variable
var45
-1
2
Atom occupied(c4-1)
NegatedAtom occupied(c4-1)
end_variable
begin_variable
var46
-1
2
Atom occupied(c4-2)
NegatedAtom occupied(c4-2)
end_variable
begin_variable
var47
-1
2
Atom visited(c0-2)
NegatedAtom visited(c0-2)
end_variable
begin_variable
var48
-1
2
Atom visited(c0-3)
NegatedAtom visited(c0-3)
end_variable
begin_variable
var49
-1
2
Atom visited(c0-4)
NegatedAtom visited(c0-4)
end_variable
begin_variable
var50
-1
2
Atom visited(c1-4)
NegatedAtom visited(c1-4)
end_variable
begin_variable
var51
-1
2
Atom visited(c1-3)
NegatedAtom visited(c1-3)
end_variable
begin_variable
var52
-1
2
Atom visited(c1-2)
NegatedAtom visited(c1-2)
end_variable
begin_variable
var53
-1
2
Atom visited(c1-1)
NegatedAtom visited(c1-1)
end_variable
begin_variable
var54
-1
2
Atom visited(c1-0)
NegatedAtom visited(c1-0)
end_variable
begin_variable
var55
-1
2
Atom visited(c2-0)
NegatedAtom visited(c2-0)
end_variable
begin_variable
var56
-1
2
Atom visited(c2-1)
NegatedAtom visited(c2-1)
end_variable
begin_variable
var57
-1
2
Atom visited(c2-2)
NegatedAtom visited(c2-2)
end_variable
begin_variable
var58
-1
2
Atom visited(c2-3)
NegatedAtom visited(c2-3)
end_variable
begin_variable
var59
-1
2
Atom visited(c2-4)
NegatedAtom visited(c2-4)
end_variable
begin_variable
var60
-1
2
Atom visited(c2-5)
NegatedAtom visited(c2-5)
end_variable
begin_variable
var61
-1
2
Atom visited(c1-5)
NegatedAtom visited(c1-5)
end_variable
begin_variable
var62
-1
2
Atom visited(c1-6)
NegatedAtom visited(c1-6)
end_variable
begin_variable
var63
-1
2
Atom visited(c2-6)
NegatedAtom visited(c2-6)
end_variable
begin_variable
var64
-1
2
Atom visited(c3-6)
NegatedAtom visited(c3-6)
end_variable
begin_variable
var65
-1
2
Atom visited(c4-6)
NegatedAtom visited(c4-6)
end_variable
begin_variable
var66
-1
2
Atom visited(c4-5)
NegatedAtom visited(c4-5)
end_variable
begin_variable
var67
-1
2
Atom visited(c5-5)
NegatedAtom visited(c5-5)
end_variable
begin_variable
var68
-1
2
Atom visited(c5-6)
NegatedAtom visited(c5-6)
end_variable
begin_variable
var69
-1
2
Atom visited(c5-4)
NegatedAtom visited(c5-4)
end_variable
begin_variable
var70
-1
2
Atom visited(c5-3)
NegatedAtom visited(c5-3)
end_variable
begin_variable
var71
-1
2
Atom visited(c4-3)
NegatedAtom visited(c4-3)
end_variable
begin_variable
var72
-1
2
Atom visited(c3-3)
NegatedAtom visited(c3-3)
end_variable
begin_variable
var73
-1
2
Atom visited(c3-4)
NegatedAtom visited(c3-4)
end_variable
begin_variable
var74
-1
2
Atom visited(c3-2)
NegatedAtom visited(c3-2)
end_variable
begin_variable
var75
-1
2
Atom visited(c3-1)
NegatedAtom visited(c3-1)
end_variable
begin_variable
var76
-1
2
Atom visited(c3-0)
NegatedAtom visited(c3-0)
end_variable
begin_variable
var77
-1
2
Atom visited(c4-0)
NegatedAtom visited(c4-0)
end_variable
begin_variable
var78
-1
2
Atom visited(c4-1)
NegatedAtom visited(c4-1)
end_variable
begin_variable
var79
-1
2
Atom visited(c4-2)
NegatedAtom visited(c4-2)
end_variable
begin_variable
var80
-1
2
Atom visited(c5-2)
NegatedAtom visited(c5-2)
end_variable
begin_variable
var81
-1
2
Atom visited(c5-1)
NegatedAtom visited(c5-1)
end_variable
begin_variable
var82
-1
2
Atom visited(c5-0)
NegatedAtom visited(c5-0)
end_variable
begin_variable
var83
-1
2
Atom visited(c6-0)
NegatedAtom visited(c6-0)
end_variable
begin_variable
var84
-1
2
Atom visited(c6-1)
NegatedAtom visited(c6-1)
end_variable
begin_variable
var85
-1
2
Atom visited(c6-2)
NegatedAtom visited(c6-2)
end_variable
begin_variable
var86
-1
2
Atom visited(c6-3)
NegatedAtom visited(c6-3)
end_variable
begin_variable
var87
-1
2
Atom visited(c6-4)
NegatedAtom visited(c6-4)
end_variable
begin_variable
var88
-1
2
Atom visited(c6-5)
NegatedAtom visited(c6-5)
end_variable
begin_variable
var89
-1
2
Atom visited(c0-6)
NegatedAtom visited(c0-6)
end_variable
0
begin_state
1
0
1
1
1
1
1
1
1
1
1
1
0
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
0
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
end_state
begin_goal
43
47 0
48 0
49 0
50 0
51 0
52 0
53 0
54 0
55 0
56 0
57 0
58 0
59 0
60 0
61 0
62 0
63 0
64 0
65 0
66 0
67 0
68 0
69 0
70 0
71 0
72 0
73 0
74 0
75 0
76 0
77 0
78 0
79 0
80 0
81 0
82 0
83 0
84 0
85 0
86 0
87 0
88 0
89 0
end_goal
284
begin_operator
move r0 c0-0 c0-1
0
3
0 41 0 1
0 1 -1 1
0 12 1 0
1
end_operator
begin_operator
move r0 c0-0 c1-0
0
4
0 41 0 6
0 1 -1 1
0 13 1 0
0 54 -1 0
1
end_operator
begin_operator
move r0 c0-1 c0-0
0
3
0 41 1 0
0 1 1 0
0 12 -1 1
1
end_operator
begin_operator
move r0 c0-1 c0-2
0
4
0 41 1 2
0 12 -1 1
0 15 1 0
0 47 -1 0
1
end_operator
begin_operator
move r0 c0-1 c1-1
0
4
0 41 1 7
0 12 -1 1
0 30 1 0
0 53 -1 0
1
end_operator
begin_operator
move r0 c0-2 c0-1
0
3
0 41 2 1
0 12 1 0
0 15 -1 1
1
end_operator
begin_operator
move r0 c0-2 c0-3
0
4
0 41 2 3
0 15 -1 1
0 14 1 0
0 48 -1 0
1
end_operator
begin_operator
move r0 c0-2 c1-2
0
4
0 41 2 8
0 15 -1 1
0 36 1 0
0 52 -1 0
1
end_operator
begin_operator
move r0 c0-3 c0-2
0
4
0 41 3 2
0 15 1 0
0 14 -1 1
0 47 -1 0
1
end_operator
begin_operator
move r0 c0-3 c0-4
0
4
0 41 3 4
0 14 -1 1
0 2 1 0
0 49 -1 0
1
end_operator
begin_operator
move r0 c0-3 c1-3
0
4
0 41 3 9
0 14 -1 1
0 37 1 0
0 51 -1 0
1
end_operator
begin_operator
move r0 c0-4 c0-3
0
4
0 41 4 3
0 14 1 0
0 2 -1 1
0 48 -1 0
1
end_operator
begin_operator
move r0 c0-4 c1-4
0
4
0 41 4 10
0 2 -1 1
0 33 1 0
0 50 -1 0
1
end_operator
begin_operator
move r0 c0-6 c1-6
0
4
0 41 5 12
0 0 -1 1
0 10 1 0
0 62 -1 0
1
end_operator
begin_operator
move r0 c1-0 c0-0
0
3
0 41 6 0
0 1 1 0
0 13 -1 1
1
end_operator
begin_operator
move r0 c1-0 c1-1
0
4
0 41 6 7
0 13 -1 1
0 30 1 0
0 53 -1 0
1
end_operator
begin_operator
move r0 c1-0 c2-0
0
4
0 41 6 13
0 13 -1 1
0 21 1 0
0 55 -1 0
1
end_operator
begin_operator
move r0 c1-1 c0-1
0
3
0 41 7 1
0 12 1 0
0 30 -1 1
1
end_operator
begin_operator
move r0 c1-1 c1-0
0
4
0 41 7 6
0 13 1 0
0 30 -1 1
0 54 -1 0
1
end_operator
begin_operator
move r0 c1-1 c1-2
0
4
0 41 7 8
0 30 -1 1
0 36 1 0
0 52 -1 0
1
end_operator
begin_operator
move r0 c1-1 c2-1
0
4
0 41 7 14
0 30 -1 1
0 39 1 0
0 56 -1 0
1
end_operator
begin_operator
move r0 c1-2 c0-2
0
4
0 41 8 2
0 15 1 0
0 36 -1 1
0 47 -1 0
1
end_operator
begin_operator
move r0 c1-2 c1-1
0
4
0 41 8 7
0 30 1 0
0 36 -1 1
0 53 -1 0
1
end_operator
begin_operator
move r0 c1-2 c1-3
0
4
0 41 8 9
0 36 -1 1
0 37 1 0
0 51 -1 0
1
end_operator
begin_operator
move r0 c1-2 c2-2
0
4
0 41 8 15
0 36 -1 1
0 40 1 0
0 57 -1 0
1
end_operator
begin_operator
move r0 c1-3 c0-3
0
4
0 41 9 3
0 14 1 0
0 37 -1 1
0 48 -1 0
1
end_operator
begin_operator
move r0 c1-3 c1-2
0
4
0 41 9 8
0 36 1 0
0 37 -1 1
0 52 -1 0
1
end_operator
begin_operator
move r0 c1-3 c1-4
0
4
0 41 9 10
0 37 -1 1
0 33 1 0
0 50 -1 0
1
end_operator
begin_operator
move r0 c1-3 c2-3
0
4
0 41 9 16
0 37 -1 1
0 38 1 0
0 58 -1 0
1
end_operator
begin_operator
move r0 c1-4 c0-4
0
4
0 41 10 4
0 2 1 0
0 33 -1 1
0 49 -1 0
1
end_operator
begin_operator
move r0 c1-4 c1-3
0
4
0 41 10 9
0 37 1 0
0 33 -1 1
0 51 -1 0
1
end_operator
begin_operator
move r0 c1-4 c1-5
0
4
0 41 10 11
0 33 -1 1
0 19 1 0
0 61 -1 0
1
end_operator
begin_operator
move r0 c1-4 c2-4
0
4
0 41 10 17
0 33 -1 1
0 34 1 0
0 59 -1 0
1
end_operator
begin_operator
move r0 c1-5 c1-4
0
4
0 41 11 10
0 33 1 0
0 19 -1 1
0 50 -1 0
1
end_operator
begin_operator
move r0 c1-5 c1-6
0
4
0 41 11 12
0 19 -1 1
0 10 1 0
0 62 -1 0
1
end_operator
begin_operator
move r0 c1-5 c2-5
0
4
0 41 11 18
0 19 -1 1
0 20 1 0
0 60 -1 0
1
end_operator
begin_operator
move r0 c1-6 c0-6
0
4
0 41 12 5
0 0 1 0
0 10 -1 1
0 89 -1 0
1
end_operator
begin_operator
move r0 c1-6 c1-5
0
4
0 41 12 11
0 19 1 0
0 10 -1 1
0 61 -1 0
1
end_operator
begin_operator
move r0 c1-6 c2-6
0
4
0 41 12 19
0 10 -1 1
0 11 1 0
0 63 -1 0
1
end_operator
begin_operator
move r0 c2-0 c1-0
0
4
0 41 13 6
0 13 1 0
0 21 -1 1
0 54 -1 0
1
end_operator
begin_operator
move r0 c2-0 c2-1
0
4
0 41 13 14
0 21 -1 1
0 39 1 0
0 56 -1 0
1
end_operator
begin_operator
move r0 c2-0 c3-0
0
4
0 41 13 20
0 21 -1 1
0 23 1 0
0 76 -1 0
1
end_operator
begin_operator
move r0 c2-1 c1-1
0
4
0 41 14 7
0 30 1 0
0 39 -1 1
0 53 -1 0
1
end_operator
begin_operator
move r0 c2-1 c2-0
0
4
0 41 14 13
0 21 1 0
0 39 -1 1
0 55 -1 0
1
end_operator
begin_operator
move r0 c2-1 c2-2
0
4
0 41 14 15
0 39 -1 1
0 40 1 0
0 57 -1 0
1
end_operator
begin_operator
move r0 c2-1 c3-1
0
4
0 41 14 21
0 39 -1 1
0 42 1 0
0 75 -1 0
1
end_operator
begin_operator
move r0 c2-2 c1-2
0
4
0 41 15 8
0 36 1 0
0 40 -1 1
0 52 -1 0
1
end_operator
begin_operator
move r0 c2-2 c2-1
0
4
0 41 15 14
0 39 1 0
0 40 -1 1
0 56 -1 0
1
end_operator
begin_operator
move r0 c2-2 c2-3
0
4
0 41 15 16
0 40 -1 1
0 38 1 0
0 58 -1 0
1
end_operator
begin_operator
move r0 c2-2 c3-2
0
4
0 41 15 22
0 40 -1 1
0 43 1 0
0 74 -1 0
1
end_operator
begin_operator
move r0 c2-3 c1-3
0
4
0 41 16 9
0 37 1 0
0 38 -1 1
0 51 -1 0
1
end_operator
begin_operator
move r0 c2-3 c2-2
0
4
0 41 16 15
0 40 1 0
0 38 -1 1
0 57 -1 0
1
end_operator
begin_operator
move r0 c2-3 c2-4
0
4
0 41 16 17
0 38 -1 1
0 34 1 0
0 59 -1 0
1
end_operator
begin_operator
move r0 c2-3 c3-3
0
4
0 41 16 23
0 38 -1 1
0 35 1 0
0 72 -1 0
1
end_operator
begin_operator
move r0 c2-4 c1-4
0
4
0 41 17 10
0 33 1 0
0 34 -1 1
0 50 -1 0
1
end_operator
begin_operator
move r0 c2-4 c2-3
0
4
0 41 17 16
0 38 1 0
0 34 -1 1
0 58 -1 0
1
end_operator
begin_operator
move r0 c2-4 c2-5
0
4
0 41 17 18
0 34 -1 1
0 20 1 0
0 60 -1 0
1
end_operator
begin_operator
move r0 c2-4 c3-4
0
4
0 41 17 24
0 34 -1 1
0 7 1 0
0 73 -1 0
1
end_operator
begin_operator
move r0 c2-5 c1-5
0
4
0 41 18 11
0 19 1 0
0 20 -1 1
0 61 -1 0
1
end_operator
begin_operator
move r0 c2-5 c2-4
0
4
0 41 18 17
0 34 1 0
0 20 -1 1
0 59 -1 0
1
end_operator
begin_operator
move r0 c2-5 c2-6
0
4
0 41 18 19
0 20 -1 1
0 11 1 0
0 63 -1 0
1
end_operator
begin_operator
move r0 c2-6 c1-6
0
4
0 41 19 12
0 10 1 0
0 11 -1 1
0 62 -1 0
1
end_operator
begin_operator
move r0 c2-6 c2-5
0
4
0 41 19 18
0 20 1 0
0 11 -1 1
0 60 -1 0
1
end_operator
begin_operator
move r0 c2-6 c3-6
0
4
0 41 19 25
0 11 -1 1
0 3 1 0
0 64 -1 0
1
end_operator
begin_operator
move r0 c3-0 c2-0
0
4
0 41 20 13
0 21 1 0
0 23 -1 1
0 55 -1 0
1
end_operator
begin_operator
move r0 c3-0 c3-1
0
4
0 41 20 21
0 23 -1 1
0 42 1 0
0 75 -1 0
1
end_operator
begin_operator
move r0 c3-0 c4-0
0
4
0 41 20 26
0 23 -1 1
0 22 1 0
0 77 -1 0
1
end_operator
begin_operator
move r0 c3-1 c2-1
0
4
0 41 21 14
0 39 1 0
0 42 -1 1
0 56 -1 0
1
end_operator
begin_operator
move r0 c3-1 c3-0
0
4
0 41 21 20
0 23 1 0
0 42 -1 1
0 76 -1 0
1
end_operator
begin_operator
move r0 c3-1 c3-2
0
4
0 41 21 22
0 42 -1 1
0 43 1 0
0 74 -1 0
1
end_operator
begin_operator
move r0 c3-1 c4-1
0
4
0 41 21 27
0 42 -1 1
0 45 1 0
0 78 -1 0
1
end_operator
begin_operator
move r0 c3-2 c2-2
0
4
0 41 22 15
0 40 1 0
0 43 -1 1
0 57 -1 0
1
end_operator
begin_operator
move r0 c3-2 c3-1
0
4
0 41 22 21
0 42 1 0
0 43 -1 1
0 75 -1 0
1
end_operator
begin_operator
move r0 c3-2 c3-3
0
4
0 41 22 23
0 43 -1 1
0 35 1 0
0 72 -1 0
1
end_operator
begin_operator
move r0 c3-2 c4-2
0
4
0 41 22 28
0 43 -1 1
0 46 1 0
0 79 -1 0
1
end_operator
begin_operator
move r0 c3-3 c2-3
0
4
0 41 23 16
0 38 1 0
0 35 -1 1
0 58 -1 0
1
end_operator
begin_operator
move r0 c3-3 c3-2
0
4
0 41 23 22
0 43 1 0
0 35 -1 1
0 74 -1 0
1
end_operator
begin_operator
move r0 c3-3 c3-4
0
4
0 41 23 24
0 35 -1 1
0 7 1 0
0 73 -1 0
1
end_operator
begin_operator
move r0 c3-3 c4-3
0
4
0 41 23 29
0 35 -1 1
0 28 1 0
0 71 -1 0
1
end_operator
begin_operator
move r0 c3-4 c2-4
0
4
0 41 24 17
0 34 1 0
0 7 -1 1
0 59 -1 0
1
end_operator
begin_operator
move r0 c3-4 c3-3
0
4
0 41 24 23
0 35 1 0
0 7 -1 1
0 72 -1 0
1
end_operator
begin_operator
move r0 c3-6 c2-6
0
4
0 41 25 19
0 11 1 0
0 3 -1 1
0 63 -1 0
1
end_operator
begin_operator
move r0 c3-6 c4-6
0
4
0 41 25 31
0 3 -1 1
0 9 1 0
0 65 -1 0
1
end_operator
begin_operator
move r0 c4-0 c3-0
0
4
0 41 26 20
0 23 1 0
0 22 -1 1
0 76 -1 0
1
end_operator
begin_operator
move r0 c4-0 c4-1
0
4
0 41 26 27
0 22 -1 1
0 45 1 0
0 78 -1 0
1
end_operator
begin_operator
move r0 c4-0 c5-0
0
4
0 41 26 32
0 22 -1 1
0 16 1 0
0 82 -1 0
1
end_operator
begin_operator
move r0 c4-1 c3-1
0
4
0 41 27 21
0 42 1 0
0 45 -1 1
0 75 -1 0
1
end_operator
begin_operator
move r0 c4-1 c4-0
0
4
0 41 27 26
0 22 1 0
0 45 -1 1
0 77 -1 0
1
end_operator
begin_operator
move r0 c4-1 c4-2
0
4
0 41 27 28
0 45 -1 1
0 46 1 0
0 79 -1 0
1
end_operator
begin_operator
move r0 c4-1 c5-1
0
4
0 41 27 33
0 45 -1 1
0 31 1 0
0 81 -1 0
1
end_operator
begin_operator
move r0 c4-2 c3-2
0
4
0 41 28 22
0 43 1 0
0 46 -1 1
0 74 -1 0
1
end_operator
begin_operator
move r0 c4-2 c4-1
0
4
0 41 28 27
0 45 1 0
0 46 -1 1
0 78 -1 0
1
end_operator
begin_operator
move r0 c4-2 c4-3
0
4
0 41 28 29
0 46 -1 1
0 28 1 0
0 71 -1 0
1
end_operator
begin_operator
move r0 c4-2 c5-2
0
4
0 41 28 34
0 46 -1 1
0 32 1 0
0 80 -1 0
1
end_operator
begin_operator
move r0 c4-3 c3-3
0
4
0 41 29 23
0 35 1 0
0 28 -1 1
0 72 -1 0
1
end_operator
begin_operator
move r0 c4-3 c4-2
0
4
0 41 29 28
0 46 1 0
0 28 -1 1
0 79 -1 0
1
end_operator
begin_operator
move r0 c4-3 c5-3
0
4
0 41 29 35
0 28 -1 1
0 29 1 0
0 70 -1 0
1
end_operator
begin_operator
move r0 c4-5 c4-6
0
4
0 41 30 31
0 4 -1 1
0 9 1 0
0 65 -1 0
1
end_operator
begin_operator
move r0 c4-5 c5-5
0
4
0 41 30 37
0 4 -1 1
0 27 1 0
0 67 -1 0
1
end_operator
begin_operator
move r0 c4-6 c3-6
0
4
0 41 31 25
0 3 1 0
0 9 -1 1
0 64 -1 0
1
end_operator
begin_operator
move r0 c4-6 c4-5
0
4
0 41 31 30
0 4 1 0
0 9 -1 1
0 66 -1 0
1
end_operator
begin_operator
move r0 c4-6 c5-6
0
4
0 41 31 38
0 9 -1 1
0 8 1 0
0 68 -1 0
1
end_operator
begin_operator
move r0 c5-0 c4-0
0
4
0 41 32 26
0 22 1 0
0 16 -1 1
0 77 -1 0
1
end_operator
begin_operator
move r0 c5-0 c5-1
0
4
0 41 32 33
0 16 -1 1
0 31 1 0
0 81 -1 0
1
end_operator
begin_operator
move r0 c5-0 c6-0
0
4
0 41 32 39
0 16 -1 1
0 5 1 0
0 83 -1 0
1
end_operator
begin_operator
move r0 c5-1 c4-1
0
4
0 41 33 27
0 45 1 0
0 31 -1 1
0 78 -1 0
1
end_operator
begin_operator
move r0 c5-1 c5-0
0
4
0 41 33 32
0 16 1 0
0 31 -1 1
0 82 -1 0
1
end_operator
begin_operator
move r0 c5-1 c5-2
0
4
0 41 33 34
0 31 -1 1
0 32 1 0
0 80 -1 0
1
end_operator
begin_operator
move r0 c5-1 c6-1
0
4
0 41 33 40
0 31 -1 1
0 17 1 0
0 84 -1 0
1
end_operator
begin_operator
move r0 c5-2 c4-2
0
4
0 41 34 28
0 46 1 0
0 32 -1 1
0 79 -1 0
1
end_operator
begin_operator
move r0 c5-2 c5-1
0
4
0 41 34 33
0 31 1 0
0 32 -1 1
0 81 -1 0
1
end_operator
begin_operator
move r0 c5-2 c5-3
0
4
0 41 34 35
0 32 -1 1
0 29 1 0
0 70 -1 0
1
end_operator
begin_operator
move r0 c5-2 c6-2
0
4
0 41 34 41
0 32 -1 1
0 24 1 0
0 85 -1 0
1
end_operator
begin_operator
move r0 c5-3 c4-3
0
4
0 41 35 29
0 28 1 0
0 29 -1 1
0 71 -1 0
1
end_operator
begin_operator
move r0 c5-3 c5-2
0
4
0 41 35 34
0 32 1 0
0 29 -1 1
0 80 -1 0
1
end_operator
begin_operator
move r0 c5-3 c5-4
0
4
0 41 35 36
0 29 -1 1
0 26 1 0
0 69 -1 0
1
end_operator
begin_operator
move r0 c5-3 c6-3
0
4
0 41 35 42
0 29 -1 1
0 25 1 0
0 86 -1 0
1
end_operator
begin_operator
move r0 c5-4 c5-3
0
4
0 41 36 35
0 29 1 0
0 26 -1 1
0 70 -1 0
1
end_operator
begin_operator
move r0 c5-4 c5-5
0
4
0 41 36 37
0 26 -1 1
0 27 1 0
0 67 -1 0
1
end_operator
begin_operator
move r0 c5-4 c6-4
0
4
0 41 36 43
0 26 -1 1
0 18 1 0
0 87 -1 0
1
end_operator
begin_operator
move r0 c5-5 c4-5
0
4
0 41 37 30
0 4 1 0
0 27 -1 1
0 66 -1 0
1
end_operator
begin_operator
move r0 c5-5 c5-4
0
4
0 41 37 36
0 26 1 0
0 27 -1 1
0 69 -1 0
1
end_operator
begin_operator
move r0 c5-5 c5-6
0
4
0 41 37 38
0 27 -1 1
0 8 1 0
0 68 -1 0
1
end_operator
begin_operator
move r0 c5-5 c6-5
0
4
0 41 37 44
0 27 -1 1
0 6 1 0
0 88 -1 0
1
end_operator
begin_operator
move r0 c5-6 c4-6
0
4
0 41 38 31
0 9 1 0
0 8 -1 1
0 65 -1 0
1
end_operator
begin_operator
move r0 c5-6 c5-5
0
4
0 41 38 37
0 27 1 0
0 8 -1 1
0 67 -1 0
1
end_operator
begin_operator
move r0 c6-0 c5-0
0
4
0 41 39 32
0 16 1 0
0 5 -1 1
0 82 -1 0
1
end_operator
begin_operator
move r0 c6-0 c6-1
0
4
0 41 39 40
0 5 -1 1
0 17 1 0
0 84 -1 0
1
end_operator
begin_operator
move r0 c6-1 c5-1
0
4
0 41 40 33
0 31 1 0
0 17 -1 1
0 81 -1 0
1
end_operator
begin_operator
move r0 c6-1 c6-0
0
4
0 41 40 39
0 5 1 0
0 17 -1 1
0 83 -1 0
1
end_operator
begin_operator
move r0 c6-1 c6-2
0
4
0 41 40 41
0 17 -1 1
0 24 1 0
0 85 -1 0
1
end_operator
begin_operator
move r0 c6-2 c5-2
0
4
0 41 41 34
0 32 1 0
0 24 -1 1
0 80 -1 0
1
end_operator
begin_operator
move r0 c6-2 c6-1
0
4
0 41 41 40
0 17 1 0
0 24 -1 1
0 84 -1 0
1
end_operator
begin_operator
move r0 c6-2 c6-3
0
4
0 41 41 42
0 24 -1 1
0 25 1 0
0 86 -1 0
1
end_operator
begin_operator
move r0 c6-3 c5-3
0
4
0 41 42 35
0 29 1 0
0 25 -1 1
0 70 -1 0
1
end_operator
begin_operator
move r0 c6-3 c6-2
0
4
0 41 42 41
0 24 1 0
0 25 -1 1
0 85 -1 0
1
end_operator
begin_operator
move r0 c6-3 c6-4
0
4
0 41 42 43
0 25 -1 1
0 18 1 0
0 87 -1 0
1
end_operator
begin_operator
move r0 c6-4 c5-4
0
4
0 41 43 36
0 26 1 0
0 18 -1 1
0 69 -1 0
1
end_operator
begin_operator
move r0 c6-4 c6-3
0
4
0 41 43 42
0 25 1 0
0 18 -1 1
0 86 -1 0
1
end_operator
begin_operator
move r0 c6-4 c6-5
0
4
0 41 43 44
0 18 -1 1
0 6 1 0
0 88 -1 0
1
end_operator
begin_operator
move r0 c6-5 c5-5
0
4
0 41 44 37
0 27 1 0
0 6 -1 1
0 67 -1 0
1
end_operator
begin_operator
move r0 c6-5 c6-4
0
4
0 41 44 43
0 18 1 0
0 6 -1 1
0 87 -1 0
1
end_operator
begin_operator
move r1 c0-0 c0-1
0
3
0 44 0 1
0 1 -1 1
0 12 1 0
1
end_operator
begin_operator
move r1 c0-0 c1-0
0
4
0 44 0 6
0 1 -1 1
0 13 1 0
0 54 -1 0
1
end_operator
begin_operator
move r1 c0-1 c0-0
0
3
0 44 1 0
0 1 1 0
0 12 -1 1
1
end_operator
begin_operator
move r1 c0-1 c0-2
0
4
0 44 1 2
0 12 -1 1
0 15 1 0
0 47 -1 0
1
end_operator
begin_operator
move r1 c0-1 c1-1
0
4
0 44 1 7
0 12 -1 1
0 30 1 0
0 53 -1 0
1
end_operator
begin_operator
move r1 c0-2 c0-1
0
3
0 44 2 1
0 12 1 0
0 15 -1 1
1
end_operator
begin_operator
move r1 c0-2 c0-3
0
4
0 44 2 3
0 15 -1 1
0 14 1 0
0 48 -1 0
1
end_operator
begin_operator
move r1 c0-2 c1-2
0
4
0 44 2 8
0 15 -1 1
0 36 1 0
0 52 -1 0
1
end_operator
begin_operator
move r1 c0-3 c0-2
0
4
0 44 3 2
0 15 1 0
0 14 -1 1
0 47 -1 0
1
end_operator
begin_operator
move r1 c0-3 c0-4
0
4
0 44 3 4
0 14 -1 1
0 2 1 0
0 49 -1 0
1
end_operator
begin_operator
move r1 c0-3 c1-3
0
4
0 44 3 9
0 14 -1 1
0 37 1 0
0 51 -1 0
1
end_operator
begin_operator
move r1 c0-4 c0-3
0
4
0 44 4 3
0 14 1 0
0 2 -1 1
0 48 -1 0
1
end_operator
begin_operator
move r1 c0-4 c1-4
0
4
0 44 4 10
0 2 -1 1
0 33 1 0
0 50 -1 0
1
end_operator
begin_operator
move r1 c0-6 c1-6
0
4
0 44 5 12
0 0 -1 1
0 10 1 0
0 62 -1 0
1
end_operator
begin_operator
move r1 c1-0 c0-0
0
3
0 44 6 0
0 1 1 0
0 13 -1 1
1
end_operator
begin_operator
move r1 c1-0 c1-1
0
4
0 44 6 7
0 13 -1 1
0 30 1 0
0 53 -1 0
1
end_operator
begin_operator
move r1 c1-0 c2-0
0
4
0 44 6 13
0 13 -1 1
0 21 1 0
0 55 -1 0
1
end_operator
begin_operator
move r1 c1-1 c0-1
0
3
0 44 7 1
0 12 1 0
0 30 -1 1
1
end_operator
begin_operator
move r1 c1-1 c1-0
0
4
0 44 7 6
0 13 1 0
0 30 -1 1
0 54 -1 0
1
end_operator
begin_operator
move r1 c1-1 c1-2
0
4
0 44 7 8
0 30 -1 1
0 36 1 0
0 52 -1 0
1
end_operator
begin_operator
move r1 c1-1 c2-1
0
4
0 44 7 14
0 30 -1 1
0 39 1 0
0 56 -1 0
1
end_operator
begin_operator
move r1 c1-2 c0-2
0
4
0 44 8 2
0 15 1 0
0 36 -1 1
0 47 -1 0
1
end_operator
begin_operator
move r1 c1-2 c1-1
0
4
0 44 8 7
0 30 1 0
0 36 -1 1
0 53 -1 0
1
end_operator
begin_operator
move r1 c1-2 c1-3
0
4
0 44 8 9
0 36 -1 1
0 37 1 0
0 51 -1 0
1
end_operator
begin_operator
move r1 c1-2 c2-2
0
4
0 44 8 15
0 36 -1 1
0 40 1 0
0 57 -1 0
1
end_operator
begin_operator
move r1 c1-3 c0-3
0
4
0 44 9 3
0 14 1 0
0 37 -1 1
0 48 -1 0
1
end_operator
begin_operator
move r1 c1-3 c1-2
0
4
0 44 9 8
0 36 1 0
0 37 -1 1
0 52 -1 0
1
end_operator
begin_operator
move r1 c1-3 c1-4
0
4
0 44 9 10
0 37 -1 1
0 33 1 0
0 50 -1 0
1
end_operator
begin_operator
move r1 c1-3 c2-3
0
4
0 44 9 16
0 37 -1 1
0 38 1 0
0 58 -1 0
1
end_operator
begin_operator
move r1 c1-4 c0-4
0
4
0 44 10 4
0 2 1 0
0 33 -1 1
0 49 -1 0
1
end_operator
begin_operator
move r1 c1-4 c1-3
0
4
0 44 10 9
0 37 1 0
0 33 -1 1
0 51 -1 0
1
end_operator
begin_operator
move r1 c1-4 c1-5
0
4
0 44 10 11
0 33 -1 1
0 19 1 0
0 61 -1 0
1
end_operator
begin_operator
move r1 c1-4 c2-4
0
4
0 44 10 17
0 33 -1 1
0 34 1 0
0 59 -1 0
1
end_operator
begin_operator
move r1 c1-5 c1-4
0
4
0 44 11 10
0 33 1 0
0 19 -1 1
0 50 -1 0
1
end_operator
begin_operator
move r1 c1-5 c1-6
0
4
0 44 11 12
0 19 -1 1
0 10 1 0
0 62 -1 0
1
end_operator
begin_operator
move r1 c1-5 c2-5
0
4
0 44 11 18
0 19 -1 1
0 20 1 0
0 60 -1 0
1
end_operator
begin_operator
move r1 c1-6 c0-6
0
4
0 44 12 5
0 0 1 0
0 10 -1 1
0 89 -1 0
1
end_operator
begin_operator
move r1 c1-6 c1-5
0
4
0 44 12 11
0 19 1 0
0 10 -1 1
0 61 -1 0
1
end_operator
begin_operator
move r1 c1-6 c2-6
0
4
0 44 12 19
0 10 -1 1
0 11 1 0
0 63 -1 0
1
end_operator
begin_operator
move r1 c2-0 c1-0
0
4
0 44 13 6
0 13 1 0
0 21 -1 1
0 54 -1 0
1
end_operator
begin_operator
move r1 c2-0 c2-1
0
4
0 44 13 14
0 21 -1 1
0 39 1 0
0 56 -1 0
1
end_operator
begin_operator
move r1 c2-0 c3-0
0
4
0 44 13 20
0 21 -1 1
0 23 1 0
0 76 -1 0
1
end_operator
begin_operator
move r1 c2-1 c1-1
0
4
0 44 14 7
0 30 1 0
0 39 -1 1
0 53 -1 0
1
end_operator
begin_operator
move r1 c2-1 c2-0
0
4
0 44 14 13
0 21 1 0
0 39 -1 1
0 55 -1 0
1
end_operator
begin_operator
move r1 c2-1 c2-2
0
4
0 44 14 15
0 39 -1 1
0 40 1 0
0 57 -1 0
1
end_operator
begin_operator
move r1 c2-1 c3-1
0
4
0 44 14 21
0 39 -1 1
0 42 1 0
0 75 -1 0
1
end_operator
begin_operator
move r1 c2-2 c1-2
0
4
0 44 15 8
0 36 1 0
0 40 -1 1
0 52 -1 0
1
end_operator
begin_operator
move r1 c2-2 c2-1
0
4
0 44 15 14
0 39 1 0
0 40 -1 1
0 56 -1 0
1
end_operator
begin_operator
move r1 c2-2 c2-3
0
4
0 44 15 16
0 40 -1 1
0 38 1 0
0 58 -1 0
1
end_operator
begin_operator
move r1 c2-2 c3-2
0
4
0 44 15 22
0 40 -1 1
0 43 1 0
0 74 -1 0
1
end_operator
begin_operator
move r1 c2-3 c1-3
0
4
0 44 16 9
0 37 1 0
0 38 -1 1
0 51 -1 0
1
end_operator
begin_operator
move r1 c2-3 c2-2
0
4
0 44 16 15
0 40 1 0
0 38 -1 1
0 57 -1 0
1
end_operator
begin_operator
move r1 c2-3 c2-4
0
4
0 44 16 17
0 38 -1 1
0 34 1 0
0 59 -1 0
1
end_operator
begin_operator
move r1 c2-3 c3-3
0
4
0 44 16 23
0 38 -1 1
0 35 1 0
0 72 -1 0
1
end_operator
begin_operator
move r1 c2-4 c1-4
0
4
0 44 17 10
0 33 1 0
0 34 -1 1
0 50 -1 0
1
end_operator
begin_operator
move r1 c2-4 c2-3
0
4
0 44 17 16
0 38 1 0
0 34 -1 1
0 58 -1 0
1
end_operator
begin_operator
move r1 c2-4 c2-5
0
4
0 44 17 18
0 34 -1 1
0 20 1 0
0 60 -1 0
1
end_operator
begin_operator
move r1 c2-4 c3-4
0
4
0 44 17 24
0 34 -1 1
0 7 1 0
0 73 -1 0
1
end_operator
begin_operator
move r1 c2-5 c1-5
0
4
0 44 18 11
0 19 1 0
0 20 -1 1
0 61 -1 0
1
end_operator
begin_operator
move r1 c2-5 c2-4
0
4
0 44 18 17
0 34 1 0
0 20 -1 1
0 59 -1 0
1
end_operator
begin_operator
move r1 c2-5 c2-6
0
4
0 44 18 19
0 20 -1 1
0 11 1 0
0 63 -1 0
1
end_operator
begin_operator
move r1 c2-6 c1-6
0
4
0 44 19 12
0 10 1 0
0 11 -1 1
0 62 -1 0
1
end_operator
begin_operator
move r1 c2-6 c2-5
0
4
0 44 19 18
0 20 1 0
0 11 -1 1
0 60 -1 0
1
end_operator
begin_operator
move r1 c2-6 c3-6
0
4
0 44 19 25
0 11 -1 1
0 3 1 0
0 64 -1 0
1
end_operator
begin_operator
move r1 c3-0 c2-0
0
4
0 44 20 13
0 21 1 0
0 23 -1 1
0 55 -1 0
1
end_operator
begin_operator
move r1 c3-0 c3-1
0
4
0 44 20 21
0 23 -1 1
0 42 1 0
0 75 -1 0
1
end_operator
begin_operator
move r1 c3-0 c4-0
0
4
0 44 20 26
0 23 -1 1
0 22 1 0
0 77 -1 0
1
end_operator
begin_operator
move r1 c3-1 c2-1
0
4
0 44 21 14
0 39 1 0
0 42 -1 1
0 56 -1 0
1
end_operator
begin_operator
move r1 c3-1 c3-0
0
4
0 44 21 20
0 23 1 0
0 42 -1 1
0 76 -1 0
1
end_operator
begin_operator
move r1 c3-1 c3-2
0
4
0 44 21 22
0 42 -1 1
0 43 1 0
0 74 -1 0
1
end_operator
begin_operator
move r1 c3-1 c4-1
0
4
0 44 21 27
0 42 -1 1
0 45 1 0
0 78 -1 0
1
end_operator
begin_operator
move r1 c3-2 c2-2
0
4
0 44 22 15
0 40 1 0
0 43 -1 1
0 57 -1 0
1
end_operator
begin_operator
move r1 c3-2 c3-1
0
4
0 44 22 21
0 42 1 0
0 43 -1 1
0 75 -1 0
1
end_operator
begin_operator
move r1 c3-2 c3-3
0
4
0 44 22 23
0 43 -1 1
0 35 1 0
0 72 -1 0
1
end_operator
begin_operator
move r1 c3-2 c4-2
0
4
0 44 22 28
0 43 -1 1
0 46 1 0
0 79 -1 0
1
end_operator
begin_operator
move r1 c3-3 c2-3
0
4
0 44 23 16
0 38 1 0
0 35 -1 1
0 58 -1 0
1
end_operator
begin_operator
move r1 c3-3 c3-2
0
4
0 44 23 22
0 43 1 0
0 35 -1 1
0 74 -1 0
1
end_operator
begin_operator
move r1 c3-3 c3-4
0
4
0 44 23 24
0 35 -1 1
0 7 1 0
0 73 -1 0
1
end_operator
begin_operator
move r1 c3-3 c4-3
0
4
0 44 23 29
0 35 -1 1
0 28 1 0
0 71 -1 0
1
end_operator
begin_operator
move r1 c3-4 c2-4
0
4
0 44 24 17
0 34 1 0
0 7 -1 1
0 59 -1 0
1
end_operator
begin_operator
move r1 c3-4 c3-3
0
4
0 44 24 23
0 35 1 0
0 7 -1 1
0 72 -1 0
1
end_operator
begin_operator
move r1 c3-6 c2-6
0
4
0 44 25 19
0 11 1 0
0 3 -1 1
0 63 -1 0
1
end_operator
begin_operator
move r1 c3-6 c4-6
0
4
0 44 25 31
0 3 -1 1
0 9 1 0
0 65 -1 0
1
end_operator
begin_operator
move r1 c4-0 c3-0
0
4
0 44 26 20
0 23 1 0
0 22 -1 1
0 76 -1 0
1
end_operator
begin_operator
move r1 c4-0 c4-1
0
4
0 44 26 27
0 22 -1 1
0 45 1 0
0 78 -1 0
1
end_operator
begin_operator
move r1 c4-0 c5-0
0
4
0 44 26 32
0 22 -1 1
0 16 1 0
0 82 -1 0
1
end_operator
begin_operator
move r1 c4-1 c3-1
0
4
0 44 27 21
0 42 1 0
0 45 -1 1
0 75 -1 0
1
end_operator
begin_operator
move r1 c4-1 c4-0
0
4
0 44 27 26
0 22 1 0
0 45 -1 1
0 77 -1 0
1
end_operator
begin_operator
move r1 c4-1 c4-2
0
4
0 44 27 28
0 45 -1 1
0 46 1 0
0 79 -1 0
1
end_operator
begin_operator
move r1 c4-1 c5-1
0
4
0 44 27 33
0 45 -1 1
0 31 1 0
0 81 -1 0
1
end_operator
begin_operator
move r1 c4-2 c3-2
0
4
0 44 28 22
0 43 1 0
0 46 -1 1
0 74 -1 0
1
end_operator
begin_operator
move r1 c4-2 c4-1
0
4
0 44 28 27
0 45 1 0
0 46 -1 1
0 78 -1 0
1
end_operator
begin_operator
move r1 c4-2 c4-3
0
4
0 44 28 29
0 46 -1 1
0 28 1 0
0 71 -1 0
1
end_operator
begin_operator
move r1 c4-2 c5-2
0
4
0 44 28 34
0 46 -1 1
0 32 1 0
0 80 -1 0
1
end_operator
begin_operator
move r1 c4-3 c3-3
0
4
0 44 29 23
0 35 1 0
0 28 -1 1
0 72 -1 0
1
end_operator
begin_operator
move r1 c4-3 c4-2
0
4
0 44 29 28
0 46 1 0
0 28 -1 1
0 79 -1 0
1
end_operator
begin_operator
move r1 c4-3 c5-3
0
4
0 44 29 35
0 28 -1 1
0 29 1 0
0 70 -1 0
1
end_operator
begin_operator
move r1 c4-5 c4-6
0
4
0 44 30 31
0 4 -1 1
0 9 1 0
0 65 -1 0
1
end_operator
begin_operator
move r1 c4-5 c5-5
0
4
0 44 30 37
0 4 -1 1
0 27 1 0
0 67 -1 0
1
end_operator
begin_operator
move r1 c4-6 c3-6
0
4
0 44 31 25
0 3 1 0
0 9 -1 1
0 64 -1 0
1
end_operator
begin_operator
move r1 c4-6 c4-5
0
4
0 44 31 30
0 4 1 0
0 9 -1 1
0 66 -1 0
1
end_operator
begin_operator
move r1 c4-6 c5-6
0
4
0 44 31 38
0 9 -1 1
0 8 1 0
0 68 -1 0
1
end_operator
begin_operator
move r1 c5-0 c4-0
0
4
0 44 32 26
0 22 1 0
0 16 -1 1
0 77 -1 0
1
end_operator
begin_operator
move r1 c5-0 c5-1
0
4
0 44 32 33
0 16 -1 1
0 31 1 0
0 81 -1 0
1
end_operator
begin_operator
move r1 c5-0 c6-0
0
4
0 44 32 39
0 16 -1 1
0 5 1 0
0 83 -1 0
1
end_operator
begin_operator
move r1 c5-1 c4-1
0
4
0 44 33 27
0 45 1 0
0 31 -1 1
0 78 -1 0
1
end_operator
begin_operator
move r1 c5-1 c5-0
0
4
0 44 33 32
0 16 1 0
0 31 -1 1
0 82 -1 0
1
end_operator
begin_operator
move r1 c5-1 c5-2
0
4
0 44 33 34
0 31 -1 1
0 32 1 0
0 80 -1 0
1
end_operator
begin_operator
move r1 c5-1 c6-1
0
4
0 44 33 40
0 31 -1 1
0 17 1 0
0 84 -1 0
1
end_operator
begin_operator
move r1 c5-2 c4-2
0
4
0 44 34 28
0 46 1 0
0 32 -1 1
0 79 -1 0
1
end_operator
begin_operator
move r1 c5-2 c5-1
0
4
0 44 34 33
0 31 1 0
0 32 -1 1
0 81 -1 0
1
end_operator
begin_operator
move r1 c5-2 c5-3
0
4
0 44 34 35
0 32 -1 1
0 29 1 0
0 70 -1 0
1
end_operator
begin_operator
move r1 c5-2 c6-2
0
4
0 44 34 41
0 32 -1 1
0 24 1 0
0 85 -1 0
1
end_operator
begin_operator
move r1 c5-3 c4-3
0
4
0 44 35 29
0 28 1 0
0 29 -1 1
0 71 -1 0
1
end_operator
begin_operator
move r1 c5-3 c5-2
0
4
0 44 35 34
0 32 1 0
0 29 -1 1
0 80 -1 0
1
end_operator
begin_operator
move r1 c5-3 c5-4
0
4
0 44 35 36
0 29 -1 1
0 26 1 0
0 69 -1 0
1
end_operator
begin_operator
move r1 c5-3 c6-3
0
4
0 44 35 42
0 29 -1 1
0 25 1 0
0 86 -1 0
1
end_operator
begin_operator
move r1 c5-4 c5-3
0
4
0 44 36 35
0 29 1 0
0 26 -1 1
0 70 -1 0
1
end_operator
begin_operator
move r1 c5-4 c5-5
0
4
0 44 36 37
0 26 -1 1
0 27 1 0
0 67 -1 0
1
end_operator
begin_operator
move r1 c5-4 c6-4
0
4
0 44 36 43
0 26 -1 1
0 18 1 0
0 87 -1 0
1
end_operator
begin_operator
move r1 c5-5 c4-5
0
4
0 44 37 30
0 4 1 0
0 27 -1 1
0 66 -1 0
1
end_operator
begin_operator
move r1 c5-5 c5-4
0
4
0 44 37 36
0 26 1 0
0 27 -1 1
0 69 -1 0
1
end_operator
begin_operator
move r1 c5-5 c5-6
0
4
0 44 37 38
0 27 -1 1
0 8 1 0
0 68 -1 0
1
end_operator
begin_operator
move r1 c5-5 c6-5
0
4
0 44 37 44
0 27 -1 1
0 6 1 0
0 88 -1 0
1
end_operator
begin_operator
move r1 c5-6 c4-6
0
4
0 44 38 31
0 9 1 0
0 8 -1 1
0 65 -1 0
1
end_operator
begin_operator
move r1 c5-6 c5-5
0
4
0 44 38 37
0 27 1 0
0 8 -1 1
0 67 -1 0
1
end_operator
begin_operator
move r1 c6-0 c5-0
0
4
0 44 39 32
0 16 1 0
0 5 -1 1
0 82 -1 0
1
end_operator
begin_operator
move r1 c6-0 c6-1
0
4
0 44 39 40
0 5 -1 1
0 17 1 0
0 84 -1 0
1
end_operator
begin_operator
move r1 c6-1 c5-1
0
4
0 44 40 33
0 31 1 0
0 17 -1 1
0 81 -1 0
1
end_operator
begin_operator
move r1 c6-1 c6-0
0
4
0 44 40 39
0 5 1 0
0 17 -1 1
0 83 -1 0
1
end_operator
begin_operator
move r1 c6-1 c6-2
0
4
0 44 40 41
0 17 -1 1
0 24 1 0
0 85 -1 0
1
end_operator
begin_operator
move r1 c6-2 c5-2
0
4
0 44 41 34
0 32 1 0
0 24 -1 1
0 80 -1 0
1
end_operator
begin_operator
move r1 c6-2 c6-1
0
4
0 44 41 40
0 17 1 0
0 24 -1 1
0 84 -1 0
1
end_operator
begin_operator
move r1 c6-2 c6-3
0
4
0 44 41 42
0 24 -1 1
0 25 1 0
0 86 -1 0
1
end_operator
begin_operator
move r1 c6-3 c5-3
0
4
0 44 42 35
0 29 1 0
0 25 -1 1
0 70 -1 0
1
end_operator
begin_operator
move r1 c6-3 c6-2
0
4
0 44 42 41
0 24 1 0
0 25 -1 1
0 85 -1 0
1
end_operator
begin_operator
move r1 c6-3 c6-4
0
4
0 44 42 43
0 25 -1 1
0 18 1 0
0 87 -1 0
1
end_operator
begin_operator
move r1 c6-4 c5-4
0
4
0 44 43 36
0 26 1 0
0 18 -1 1
0 69 -1 0
1
end_operator
begin_operator
move r1 c6-4 c6-3
0
4
0 44 43 42
0 25 1 0
0 18 -1 1
0 86 -1 0
1
end_operator
begin_operator
move r1 c6-4 c6-5
0
4
0 44 43 44
0 18 -1 1
0 6 1 0
0 88 -1 0
1
end_operator
begin_operator
move r1 c6-5 c5-5
0
4
0 44 44 37
0 27 1 0
0 6 -1 1
0 67 -1 0
1
end_operator
begin_operator
move r1 c6-5 c6-4
0
4
0 44 44 43
0 18 1 0
0 6 -1 1
0 87 -1 0
1
end_operator
0
