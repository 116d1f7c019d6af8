begin_version
3
end_version
begin_metric
0
end_metric
29
begin_variable
var0
-1
15
Atom holding(b1)
Atom on(b1, b10)
Atom on(b1, b11)
Atom on(b1, b12)
Atom on(b1, b13)
Atom on(b1, b14)
Atom on(b1, b2)
Atom on(b1, b3)
Atom on(b1, b4)
Atom on(b1, b5)
Atom on(b1, b6)
Atom on(b1, b7)
Atom on(b1, b8)
Atom on(b1, b9)
Atom ontable(b1)
end_variable
begin_variable
var1
-1
15
Atom holding(b3)
Atom on(b3, b1)
Atom on(b3, b10)
Atom on(b3, b11)
Atom on(b3, b12)
Atom on(b3, b13)
Atom on(b3, b14)
Atom on(b3, b2)
Atom on(b3, b4)
Atom on(b3, b5)
Atom on(b3, b6)
Atom on(b3, b7)
Atom on(b3, b8)
Atom on(b3, b9)
Atom ontable(b3)
end_variable
begin_variable
var2
-1
15
Atom holding(b5)
Atom on(b5, b1)
Atom on(b5, b10)
Atom on(b5, b11)
Atom on(b5, b12)
Atom on(b5, b13)
Atom on(b5, b14)
Atom on(b5, b2)
Atom on(b5, b3)
Atom on(b5, b4)
Atom on(b5, b6)
Atom on(b5, b7)
Atom on(b5, b8)
Atom on(b5, b9)
Atom ontable(b5)
end_variable
begin_variable
var3
-1
15
Atom holding(b6)
Atom on(b6, b1)
Atom on(b6, b10)
Atom on(b6, b11)
Atom on(b6, b12)
Atom on(b6, b13)
Atom on(b6, b14)
Atom on(b6, b2)
Atom on(b6, b3)
Atom on(b6, b4)
Atom on(b6, b5)
Atom on(b6, b7)
Atom on(b6, b8)
Atom on(b6, b9)
Atom ontable(b6)
end_variable
begin_variable
var4
-1
2
Atom clear(b1)
NegatedAtom clear(b1)
end_variable
begin_variable
var5
-1
2
Atom clear(b3)
NegatedAtom clear(b3)
end_variable
begin_variable
var6
-1
2
Atom clear(b5)
NegatedAtom clear(b5)
end_variable
begin_variable
var7
-1
2
Atom clear(b6)
NegatedAtom clear(b6)
end_variable
begin_variable
var8
-1
2
Atom clear(b10)
NegatedAtom clear(b10)
end_variable
begin_variable
var9
-1
2
Atom clear(b11)
NegatedAtom clear(b11)
end_variable
begin_variable
var10
-1
2
Atom clear(b12)
NegatedAtom clear(b12)
end_variable
begin_variable
var11
-1
2
Atom clear(b13)
NegatedAtom clear(b13)
end_variable
begin_variable
var12
-1
2
Atom clear(b14)
NegatedAtom clear(b14)
end_variable
begin_variable
var13
-1
2
Atom clear(b2)
NegatedAtom clear(b2)
end_variable
begin_variable
var14
-1
2
Atom clear(b4)
NegatedAtom clear(b4)
end_variable
begin_variable
var15
-1
2
Atom clear(b7)
NegatedAtom clear(b7)
end_variable
begin_variable
var16
-1
2
Atom clear(b8)
NegatedAtom clear(b8)
end_variable
begin_variable
var17
-1
2
Atom clear(b9)
NegatedAtom clear(b9)
end_variable
begin_variable
var18
-1
2
Atom handempty()
NegatedAtom handempty()
end_variable
begin_variable
var19
-1
15
Atom holding(b10)
Atom on(b10, b1)
Atom on(b10, b11)
Atom on(b10, b12)
Atom on(b10, b13)
Atom on(b10, b14)
Atom on(b10, b2)
Atom on(b10, b3)
Atom on(b10, b4)
Atom on(b10, b5)
Atom on(b10, b6)
Atom on(b10, b7)
Atom on(b10, b8)
Atom on(b10, b9)
Atom ontable(b10)
end_variable
begin_variable
var20
-1
15
Atom holding(b11)
Atom on(b11, b1)
Atom on(b11, b10)
Atom on(b11, b12)
Atom on(b11, b13)
Atom on(b11, b14)
Atom on(b11, b2)
Atom on(b11, b3)
Atom on(b11, b4)
Atom on(b11, b5)
Atom on(b11, b6)
Atom on(b11, b7)
Atom on(b11, b8)
Atom on(b11, b9)
Atom ontable(b11)
end_variable
begin_variable
var21
-1
15
Atom holding(b12)
Atom on(b12, b1)
Atom on(b12, b10)
Atom on(b12, b11)
Atom on(b12, b13)
Atom on(b12, b14)
Atom on(b12, b2)
Atom on(b12, b3)
Atom on(b12, b4)
Atom on(b12, b5)
Atom on(b12, b6)
Atom on(b12, b7)
Atom on(b12, b8)
Atom on(b12, b9)
Atom ontable(b12)
end_variable
begin_variable
var22
-1
15
Atom holding(b13)
Atom on(b13, b1)
Atom on(b13, b10)
Atom on(b13, b11)
Atom on(b13, b12)
Atom on(b13, b14)
Atom on(b13, b2)
Atom on(b13, b3)
Atom on(b13, b4)
Atom on(b13, b5)
Atom on(b13, b6)
Atom on(b13, b7)
Atom on(b13, b8)
Atom on(b13, b9)
Atom ontable(b13)
end_variable
begin_variable
var23
-1
15
Atom holding(b14)
Atom on(b14, b1)
Atom on(b14, b10)
Atom on(b14, b11)
Atom on(b14, b12)
Atom on(b14, b13)
Atom on(b14, b2)
Atom on(b14, b3)
Atom on(b14, b4)
Atom on(b14, b5)
Atom on(b14, b6)
Atom on(b14, b7)
Atom on(b14, b8)
Atom on(b14, b9)
Atom ontable(b14)
end_variable
begin_variable
var24
-1
15
Atom holding(b2)
Atom on(b2, b1)
Atom on(b2, b10)
Atom on(b2, b11)
Atom on(b2, b12)
Atom on(b2, b13)
Atom on(b2, b14)
Atom on(b2, b3)
Atom on(b2, b4)
Atom on(b2, b5)
Atom on(b2, b6)
Atom on(b2, b7)
Atom on(b2, b8)
Atom on(b2, b9)
Atom ontable(b2)
end_variable
begin_variable
var25
-1
15
Atom holding(b4)
Atom on(b4, b1)
Atom on(b4, b10)
Atom on(b4, b11)
Atom on(b4, b12)
Atom on(b4, b13)
Atom on(b4, b14)
Atom on(b4, b2)
Atom on(b4, b3)
Atom on(b4, b5)
Atom on(b4, b6)
Atom on(b4, b7)
Atom on(b4, b8)
Atom on(b4, b9)
Atom ontable(b4)
end_variable
begin_variable
var26
-1
15
Atom holding(b7)
Atom on(b7, b1)
Atom on(b7, b10)
Atom on(b7, b11)
Atom on(b7, b12)
Atom on(b7, b13)
Atom on(b7, b14)
Atom on(b7, b2)
Atom on(b7, b3)
Atom on(b7, b4)
Atom on(b7, b5)
Atom on(b7, b6)
Atom on(b7, b8)
Atom on(b7, b9)
Atom ontable(b7)
end_variable
begin_variable
var27
-1
15
Atom holding(b8)
Atom on(b8, b1)
Atom on(b8, b10)
Atom on(b8, b11)
Atom on(b8, b12)
Atom on(b8, b13)
Atom on(b8, b14)
Atom on(b8, b2)
Atom on(b8, b3)
Atom on(b8, b4)
Atom on(b8, b5)
Atom on(b8, b6)
Atom on(b8, b7)
Atom on(b8, b9)
Atom ontable(b8)
end_variable
begin_variable
var28
-1
15
Atom holding(b9)
Atom on(b9, b1)
Atom on(b9, b10)
Atom on(b9, b11)
Atom on(b9, b12)
Atom on(b9, b13)
Atom on(b9, b14)
Atom on(b9, b2)
Atom on(b9, b3)
Atom on(b9, b4)
Atom on(b9, b5)
Atom on(b9, b6)
Atom on(b9, b7)
Atom on(b9, b8)
Atom ontable(b9)
end_variable
15
begin_mutex_group
15
4 0
0 0
19 1
20 1
21 1
22 1
23 1
24 1
1 1
25 1
2 1
3 1
26 1
27 1
28 1
end_mutex_group
begin_mutex_group
15
8 0
0 1
19 0
20 2
21 2
22 2
23 2
24 2
1 2
25 2
2 2
3 2
26 2
27 2
28 2
end_mutex_group
begin_mutex_group
15
9 0
0 2
19 2
20 0
21 3
22 3
23 3
24 3
1 3
25 3
2 3
3 3
26 3
27 3
28 3
end_mutex_group
begin_mutex_group
15
10 0
0 3
19 3
20 3
21 0
22 4
23 4
24 4
1 4
25 4
2 4
3 4
26 4
27 4
28 4
end_mutex_group
begin_mutex_group
15
11 0
0 4
19 4
20 4
21 4
22 0
23 5
24 5
1 5
25 5
2 5
3 5
26 5
27 5
28 5
end_mutex_group
begin_mutex_group
15
12 0
0 5
19 5
20 5
21 5
22 5
23 0
24 6
1 6
25 6
2 6
3 6
26 6
27 6
28 6
end_mutex_group
begin_mutex_group
15
13 0
0 6
19 6
20 6
21 6
22 6
23 6
24 0
1 7
25 7
2 7
3 7
26 7
27 7
28 7
end_mutex_group
begin_mutex_group
15
5 0
0 7
19 7
20 7
21 7
22 7
23 7
24 7
1 0
25 8
2 8
3 8
26 8
27 8
28 8
end_mutex_group
begin_mutex_group
15
14 0
0 8
19 8
20 8
21 8
22 8
23 8
24 8
1 8
25 0
2 9
3 9
26 9
27 9
28 9
end_mutex_group
begin_mutex_group
15
6 0
0 9
19 9
20 9
21 9
22 9
23 9
24 9
1 9
25 9
2 0
3 10
26 10
27 10
28 10
end_mutex_group
begin_mutex_group
15
7 0
0 10
19 10
20 10
21 10
22 10
23 10
24 10
1 10
25 10
2 10
3 0
26 11
27 11
28 11
end_mutex_group
begin_mutex_group
15
15 0
0 11
19 11
20 11
21 11
22 11
23 11
24 11
1 11
25 11
2 11
3 11
26 0
27 12
28 12
end_mutex_group
begin_mutex_group
15
16 0
0 12
19 12
20 12
21 12
22 12
23 12
24 12
1 12
25 12
2 12
3 12
26 12
27 0
28 13
end_mutex_group
begin_mutex_group
15
17 0
0 13
19 13
20 13
21 13
22 13
23 13
24 13
1 13
25 13
2 13
3 13
26 13
27 13
28 0
end_mutex_group
begin_mutex_group
15
18 0
0 0
19 0
20 0
21 0
22 0
23 0
24 0
1 0
25 0
2 0
3 0
26 0
27 0
28 0
end_mutex_group
begin_state
2
2
14
11
1
0
0
1
1
1
0
0
1
0
0
1
1
0
0
14
5
12
14
14
14
14
1
14
11
end_state
begin_goal
10
19 9
20 3
21 4
22 1
23 3
24 2
25 7
26 8
27 12
28 11
end_goal
392
begin_operator
pick-up b1
0
3
0 4 0 1
0 18 0 1
0 0 14 0
1
end_operator
begin_operator
pick-up b10
0
3
0 8 0 1
0 18 0 1
0 19 14 0
1
end_operator
begin_operator
pick-up b11
0
3
0 9 0 1
0 18 0 1
0 20 14 0
1
end_operator
begin_operator
pick-up b12
0
3
0 10 0 1
0 18 0 1
0 21 14 0
1
end_operator
begin_operator
pick-up b13
0
3
0 11 0 1
0 18 0 1
0 22 14 0
1
end_operator
begin_operator
pick-up b14
0
3
0 12 0 1
0 18 0 1
0 23 14 0
1
end_operator
begin_operator
pick-up b2
0
3
0 13 0 1
0 18 0 1
0 24 14 0
1
end_operator
begin_operator
pick-up b3
0
3
0 5 0 1
0 18 0 1
0 1 14 0
1
end_operator
begin_operator
pick-up b4
0
3
0 14 0 1
0 18 0 1
0 25 14 0
1
end_operator
begin_operator
pick-up b5
0
3
0 6 0 1
0 18 0 1
0 2 14 0
1
end_operator
begin_operator
pick-up b6
0
3
0 7 0 1
0 18 0 1
0 3 14 0
1
end_operator
begin_operator
pick-up b7
0
3
0 15 0 1
0 18 0 1
0 26 14 0
1
end_operator
begin_operator
pick-up b8
0
3
0 16 0 1
0 18 0 1
0 27 14 0
1
end_operator
begin_operator
pick-up b9
0
3
0 17 0 1
0 18 0 1
0 28 14 0
1
end_operator
begin_operator
put-down b1
0
3
0 4 -1 0
0 18 -1 0
0 0 0 14
1
end_operator
begin_operator
put-down b10
0
3
0 8 -1 0
0 18 -1 0
0 19 0 14
1
end_operator
begin_operator
put-down b11
0
3
0 9 -1 0
0 18 -1 0
0 20 0 14
1
end_operator
begin_operator
put-down b12
0
3
0 10 -1 0
0 18 -1 0
0 21 0 14
1
end_operator
begin_operator
put-down b13
0
3
0 11 -1 0
0 18 -1 0
0 22 0 14
1
end_operator
begin_operator
put-down b14
0
3
0 12 -1 0
0 18 -1 0
0 23 0 14
1
end_operator
begin_operator
put-down b2
0
3
0 13 -1 0
0 18 -1 0
0 24 0 14
1
end_operator
begin_operator
put-down b3
0
3
0 5 -1 0
0 18 -1 0
0 1 0 14
1
end_operator
begin_operator
put-down b4
0
3
0 14 -1 0
0 18 -1 0
0 25 0 14
1
end_operator
begin_operator
put-down b5
0
3
0 6 -1 0
0 18 -1 0
0 2 0 14
1
end_operator
begin_operator
put-down b6
0
3
0 7 -1 0
0 18 -1 0
0 3 0 14
1
end_operator
begin_operator
put-down b7
0
3
0 15 -1 0
0 18 -1 0
0 26 0 14
1
end_operator
begin_operator
put-down b8
0
3
0 16 -1 0
0 18 -1 0
0 27 0 14
1
end_operator
begin_operator
put-down b9
0
3
0 17 -1 0
0 18 -1 0
0 28 0 14
1
end_operator
begin_operator
stack b1 b10
0
4
0 4 -1 0
0 8 0 1
0 18 -1 0
0 0 0 1
1
end_operator
begin_operator
stack b1 b11
0
4
0 4 -1 0
0 9 0 1
0 18 -1 0
0 0 0 2
1
end_operator
begin_operator
stack b1 b12
0
4
0 4 -1 0
0 10 0 1
0 18 -1 0
0 0 0 3
1
end_operator
begin_operator
stack b1 b13
0
4
0 4 -1 0
0 11 0 1
0 18 -1 0
0 0 0 4
1
end_operator
begin_operator
stack b1 b14
0
4
0 4 -1 0
0 12 0 1
0 18 -1 0
0 0 0 5
1
end_operator
begin_operator
stack b1 b2
0
4
0 4 -1 0
0 13 0 1
0 18 -1 0
0 0 0 6
1
end_operator
begin_operator
stack b1 b3
0
4
0 4 -1 0
0 5 0 1
0 18 -1 0
0 0 0 7
1
end_operator
begin_operator
stack b1 b4
0
4
0 4 -1 0
0 14 0 1
0 18 -1 0
0 0 0 8
1
end_operator
begin_operator
stack b1 b5
0
4
0 4 -1 0
0 6 0 1
0 18 -1 0
0 0 0 9
1
end_operator
begin_operator
stack b1 b6
0
4
0 4 -1 0
0 7 0 1
0 18 -1 0
0 0 0 10
1
end_operator
begin_operator
stack b1 b7
0
4
0 4 -1 0
0 15 0 1
0 18 -1 0
0 0 0 11
1
end_operator
begin_operator
stack b1 b8
0
4
0 4 -1 0
0 16 0 1
0 18 -1 0
0 0 0 12
1
end_operator
begin_operator
stack b1 b9
0
4
0 4 -1 0
0 17 0 1
0 18 -1 0
0 0 0 13
1
end_operator
begin_operator
stack b10 b1
0
4
0 4 0 1
0 8 -1 0
0 18 -1 0
0 19 0 1
1
end_operator
begin_operator
stack b10 b11
0
4
0 8 -1 0
0 9 0 1
0 18 -1 0
0 19 0 2
1
end_operator
begin_operator
stack b10 b12
0
4
0 8 -1 0
0 10 0 1
0 18 -1 0
0 19 0 3
1
end_operator
begin_operator
stack b10 b13
0
4
0 8 -1 0
0 11 0 1
0 18 -1 0
0 19 0 4
1
end_operator
begin_operator
stack b10 b14
0
4
0 8 -1 0
0 12 0 1
0 18 -1 0
0 19 0 5
1
end_operator
begin_operator
stack b10 b2
0
4
0 8 -1 0
0 13 0 1
0 18 -1 0
0 19 0 6
1
end_operator
begin_operator
stack b10 b3
0
4
0 8 -1 0
0 5 0 1
0 18 -1 0
0 19 0 7
1
end_operator
begin_operator
stack b10 b4
0
4
0 8 -1 0
0 14 0 1
0 18 -1 0
0 19 0 8
1
end_operator
begin_operator
stack b10 b5
0
4
0 8 -1 0
0 6 0 1
0 18 -1 0
0 19 0 9
1
end_operator
begin_operator
stack b10 b6
0
4
0 8 -1 0
0 7 0 1
0 18 -1 0
0 19 0 10
1
end_operator
begin_operator
stack b10 b7
0
4
0 8 -1 0
0 15 0 1
0 18 -1 0
0 19 0 11
1
end_operator
begin_operator
stack b10 b8
0
4
0 8 -1 0
0 16 0 1
0 18 -1 0
0 19 0 12
1
end_operator
begin_operator
stack b10 b9
0
4
0 8 -1 0
0 17 0 1
0 18 -1 0
0 19 0 13
1
end_operator
begin_operator
stack b11 b1
0
4
0 4 0 1
0 9 -1 0
0 18 -1 0
0 20 0 1
1
end_operator
begin_operator
stack b11 b10
0
4
0 8 0 1
0 9 -1 0
0 18 -1 0
0 20 0 2
1
end_operator
begin_operator
stack b11 b12
0
4
0 9 -1 0
0 10 0 1
0 18 -1 0
0 20 0 3
1
end_operator
begin_operator
stack b11 b13
0
4
0 9 -1 0
0 11 0 1
0 18 -1 0
0 20 0 4
1
end_operator
begin_operator
stack b11 b14
0
4
0 9 -1 0
0 12 0 1
0 18 -1 0
0 20 0 5
1
end_operator
begin_operator
stack b11 b2
0
4
0 9 -1 0
0 13 0 1
0 18 -1 0
0 20 0 6
1
end_operator
begin_operator
stack b11 b3
0
4
0 9 -1 0
0 5 0 1
0 18 -1 0
0 20 0 7
1
end_operator
begin_operator
stack b11 b4
0
4
0 9 -1 0
0 14 0 1
0 18 -1 0
0 20 0 8
1
end_operator
begin_operator
stack b11 b5
0
4
0 9 -1 0
0 6 0 1
0 18 -1 0
0 20 0 9
1
end_operator
begin_operator
stack b11 b6
0
4
0 9 -1 0
0 7 0 1
0 18 -1 0
0 20 0 10
1
end_operator
begin_operator
stack b11 b7
0
4
0 9 -1 0
0 15 0 1
0 18 -1 0
0 20 0 11
1
end_operator
begin_operator
stack b11 b8
0
4
0 9 -1 0
0 16 0 1
0 18 -1 0
0 20 0 12
1
end_operator
begin_operator
stack b11 b9
0
4
0 9 -1 0
0 17 0 1
0 18 -1 0
0 20 0 13
1
end_operator
begin_operator
stack b12 b1
0
4
0 4 0 1
0 10 -1 0
0 18 -1 0
0 21 0 1
1
end_operator
begin_operator
stack b12 b10
0
4
0 8 0 1
0 10 -1 0
0 18 -1 0
0 21 0 2
1
end_operator
begin_operator
stack b12 b11
0
4
0 9 0 1
0 10 -1 0
0 18 -1 0
0 21 0 3
1
end_operator
begin_operator
stack b12 b13
0
4
0 10 -1 0
0 11 0 1
0 18 -1 0
0 21 0 4
1
end_operator
begin_operator
stack b12 b14
0
4
0 10 -1 0
0 12 0 1
0 18 -1 0
0 21 0 5
1
end_operator
begin_operator
stack b12 b2
0
4
0 10 -1 0
0 13 0 1
0 18 -1 0
0 21 0 6
1
end_operator
begin_operator
stack b12 b3
0
4
0 10 -1 0
0 5 0 1
0 18 -1 0
0 21 0 7
1
end_operator
begin_operator
stack b12 b4
0
4
0 10 -1 0
0 14 0 1
0 18 -1 0
0 21 0 8
1
end_operator
begin_operator
stack b12 b5
0
4
0 10 -1 0
0 6 0 1
0 18 -1 0
0 21 0 9
1
end_operator
begin_operator
stack b12 b6
0
4
0 10 -1 0
0 7 0 1
0 18 -1 0
0 21 0 10
1
end_operator
begin_operator
stack b12 b7
0
4
0 10 -1 0
0 15 0 1
0 18 -1 0
0 21 0 11
1
end_operator
begin_operator
stack b12 b8
0
4
0 10 -1 0
0 16 0 1
0 18 -1 0
0 21 0 12
1
end_operator
begin_operator
stack b12 b9
0
4
0 10 -1 0
0 17 0 1
0 18 -1 0
0 21 0 13
1
end_operator
begin_operator
stack b13 b1
0
4
0 4 0 1
0 11 -1 0
0 18 -1 0
0 22 0 1
1
end_operator
begin_operator
stack b13 b10
0
4
0 8 0 1
0 11 -1 0
0 18 -1 0
0 22 0 2
1
end_operator
begin_operator
stack b13 b11
0
4
0 9 0 1
0 11 -1 0
0 18 -1 0
0 22 0 3
1
end_operator
begin_operator
stack b13 b12
0
4
0 10 0 1
0 11 -1 0
0 18 -1 0
0 22 0 4
1
end_operator
begin_operator
stack b13 b14
0
4
0 11 -1 0
0 12 0 1
0 18 -1 0
0 22 0 5
1
end_operator
begin_operator
stack b13 b2
0
4
0 11 -1 0
0 13 0 1
0 18 -1 0
0 22 0 6
1
end_operator
begin_operator
stack b13 b3
0
4
0 11 -1 0
0 5 0 1
0 18 -1 0
0 22 0 7
1
end_operator
begin_operator
stack b13 b4
0
4
0 11 -1 0
0 14 0 1
0 18 -1 0
0 22 0 8
1
end_operator
begin_operator
stack b13 b5
0
4
0 11 -1 0
0 6 0 1
0 18 -1 0
0 22 0 9
1
end_operator
begin_operator
stack b13 b6
0
4
0 11 -1 0
0 7 0 1
0 18 -1 0
0 22 0 10
1
end_operator
begin_operator
stack b13 b7
0
4
0 11 -1 0
0 15 0 1
0 18 -1 0
0 22 0 11
1
end_operator
begin_operator
stack b13 b8
0
4
0 11 -1 0
0 16 0 1
0 18 -1 0
0 22 0 12
1
end_operator
begin_operator
stack b13 b9
0
4
0 11 -1 0
0 17 0 1
0 18 -1 0
0 22 0 13
1
end_operator
begin_operator
stack b14 b1
0
4
0 4 0 1
0 12 -1 0
0 18 -1 0
0 23 0 1
1
end_operator
begin_operator
stack b14 b10
0
4
0 8 0 1
0 12 -1 0
0 18 -1 0
0 23 0 2
1
end_operator
begin_operator
stack b14 b11
0
4
0 9 0 1
0 12 -1 0
0 18 -1 0
0 23 0 3
1
end_operator
begin_operator
stack b14 b12
0
4
0 10 0 1
0 12 -1 0
0 18 -1 0
0 23 0 4
1
end_operator
begin_operator
stack b14 b13
0
4
0 11 0 1
0 12 -1 0
0 18 -1 0
0 23 0 5
1
end_operator
begin_operator
stack b14 b2
0
4
0 12 -1 0
0 13 0 1
0 18 -1 0
0 23 0 6
1
end_operator
begin_operator
stack b14 b3
0
4
0 12 -1 0
0 5 0 1
0 18 -1 0
0 23 0 7
1
end_operator
begin_operator
stack b14 b4
0
4
0 12 -1 0
0 14 0 1
0 18 -1 0
0 23 0 8
1
end_operator
begin_operator
stack b14 b5
0
4
0 12 -1 0
0 6 0 1
0 18 -1 0
0 23 0 9
1
end_operator
begin_operator
stack b14 b6
0
4
0 12 -1 0
0 7 0 1
0 18 -1 0
0 23 0 10
1
end_operator
begin_operator
stack b14 b7
0
4
0 12 -1 0
0 15 0 1
0 18 -1 0
0 23 0 11
1
end_operator
begin_operator
stack b14 b8
0
4
0 12 -1 0
0 16 0 1
0 18 -1 0
0 23 0 12
1
end_operator
begin_operator
stack b14 b9
0
4
0 12 -1 0
0 17 0 1
0 18 -1 0
0 23 0 13
1
end_operator
begin_operator
stack b2 b1
0
4
0 4 0 1
0 13 -1 0
0 18 -1 0
0 24 0 1
1
end_operator
begin_operator
stack b2 b10
0
4
0 8 0 1
0 13 -1 0
0 18 -1 0
0 24 0 2
1
end_operator
begin_operator
stack b2 b11
0
4
0 9 0 1
0 13 -1 0
0 18 -1 0
0 24 0 3
1
end_operator
begin_operator
stack b2 b12
0
4
0 10 0 1
0 13 -1 0
0 18 -1 0
0 24 0 4
1
end_operator
begin_operator
stack b2 b13
0
4
0 11 0 1
0 13 -1 0
0 18 -1 0
0 24 0 5
1
end_operator
begin_operator
stack b2 b14
0
4
0 12 0 1
0 13 -1 0
0 18 -1 0
0 24 0 6
1
end_operator
begin_operator
stack b2 b3
0
4
0 13 -1 0
0 5 0 1
0 18 -1 0
0 24 0 7
1
end_operator
begin_operator
stack b2 b4
0
4
0 13 -1 0
0 14 0 1
0 18 -1 0
0 24 0 8
1
end_operator
begin_operator
stack b2 b5
0
4
0 13 -1 0
0 6 0 1
0 18 -1 0
0 24 0 9
1
end_operator
begin_operator
stack b2 b6
0
4
0 13 -1 0
0 7 0 1
0 18 -1 0
0 24 0 10
1
end_operator
begin_operator
stack b2 b7
0
4
0 13 -1 0
0 15 0 1
0 18 -1 0
0 24 0 11
1
end_operator
begin_operator
stack b2 b8
0
4
0 13 -1 0
0 16 0 1
0 18 -1 0
0 24 0 12
1
end_operator
begin_operator
stack b2 b9
0
4
0 13 -1 0
0 17 0 1
0 18 -1 0
0 24 0 13
1
end_operator
begin_operator
stack b3 b1
0
4
0 4 0 1
0 5 -1 0
0 18 -1 0
0 1 0 1
1
end_operator
begin_operator
stack b3 b10
0
4
0 8 0 1
0 5 -1 0
0 18 -1 0
0 1 0 2
1
end_operator
begin_operator
stack b3 b11
0
4
0 9 0 1
0 5 -1 0
0 18 -1 0
0 1 0 3
1
end_operator
begin_operator
stack b3 b12
0
4
0 10 0 1
0 5 -1 0
0 18 -1 0
0 1 0 4
1
end_operator
begin_operator
stack b3 b13
0
4
0 11 0 1
0 5 -1 0
0 18 -1 0
0 1 0 5
1
end_operator
begin_operator
stack b3 b14
0
4
0 12 0 1
0 5 -1 0
0 18 -1 0
0 1 0 6
1
end_operator
begin_operator
stack b3 b2
0
4
0 13 0 1
0 5 -1 0
0 18 -1 0
0 1 0 7
1
end_operator
begin_operator
stack b3 b4
0
4
0 5 -1 0
0 14 0 1
0 18 -1 0
0 1 0 8
1
end_operator
begin_operator
stack b3 b5
0
4
0 5 -1 0
0 6 0 1
0 18 -1 0
0 1 0 9
1
end_operator
begin_operator
stack b3 b6
0
4
0 5 -1 0
0 7 0 1
0 18 -1 0
0 1 0 10
1
end_operator
begin_operator
stack b3 b7
0
4
0 5 -1 0
0 15 0 1
0 18 -1 0
0 1 0 11
1
end_operator
begin_operator
stack b3 b8
0
4
0 5 -1 0
0 16 0 1
0 18 -1 0
0 1 0 12
1
end_operator
begin_operator
stack b3 b9
0
4
0 5 -1 0
0 17 0 1
0 18 -1 0
0 1 0 13
1
end_operator
begin_operator
stack b4 b1
0
4
0 4 0 1
0 14 -1 0
0 18 -1 0
0 25 0 1
1
end_operator
begin_operator
stack b4 b10
0
4
0 8 0 1
0 14 -1 0
0 18 -1 0
0 25 0 2
1
end_operator
begin_operator
stack b4 b11
0
4
0 9 0 1
0 14 -1 0
0 18 -1 0
0 25 0 3
1
end_operator
begin_operator
stack b4 b12
0
4
0 10 0 1
0 14 -1 0
0 18 -1 0
0 25 0 4
1
end_operator
begin_operator
stack b4 b13
0
4
0 11 0 1
0 14 -1 0
0 18 -1 0
0 25 0 5
1
end_operator
begin_operator
stack b4 b14
0
4
0 12 0 1
0 14 -1 0
0 18 -1 0
0 25 0 6
1
end_operator
begin_operator
stack b4 b2
0
4
0 13 0 1
0 14 -1 0
0 18 -1 0
0 25 0 7
1
end_operator
begin_operator
stack b4 b3
0
4
0 5 0 1
0 14 -1 0
0 18 -1 0
0 25 0 8
1
end_operator
begin_operator
stack b4 b5
0
4
0 14 -1 0
0 6 0 1
0 18 -1 0
0 25 0 9
1
end_operator
begin_operator
stack b4 b6
0
4
0 14 -1 0
0 7 0 1
0 18 -1 0
0 25 0 10
1
end_operator
begin_operator
stack b4 b7
0
4
0 14 -1 0
0 15 0 1
0 18 -1 0
0 25 0 11
1
end_operator
begin_operator
stack b4 b8
0
4
0 14 -1 0
0 16 0 1
0 18 -1 0
0 25 0 12
1
end_operator
begin_operator
stack b4 b9
0
4
0 14 -1 0
0 17 0 1
0 18 -1 0
0 25 0 13
1
end_operator
begin_operator
stack b5 b1
0
4
0 4 0 1
0 6 -1 0
0 18 -1 0
0 2 0 1
1
end_operator
begin_operator
stack b5 b10
0
4
0 8 0 1
0 6 -1 0
0 18 -1 0
0 2 0 2
1
end_operator
begin_operator
stack b5 b11
0
4
0 9 0 1
0 6 -1 0
0 18 -1 0
0 2 0 3
1
end_operator
begin_operator
stack b5 b12
0
4
0 10 0 1
0 6 -1 0
0 18 -1 0
0 2 0 4
1
end_operator
begin_operator
stack b5 b13
0
4
0 11 0 1
0 6 -1 0
0 18 -1 0
0 2 0 5
1
end_operator
begin_operator
stack b5 b14
0
4
0 12 0 1
0 6 -1 0
0 18 -1 0
0 2 0 6
1
end_operator
begin_operator
stack b5 b2
0
4
0 13 0 1
0 6 -1 0
0 18 -1 0
0 2 0 7
1
end_operator
begin_operator
stack b5 b3
0
4
0 5 0 1
0 6 -1 0
0 18 -1 0
0 2 0 8
1
end_operator
begin_operator
stack b5 b4
0
4
0 14 0 1
0 6 -1 0
0 18 -1 0
0 2 0 9
1
end_operator
begin_operator
stack b5 b6
0
4
0 6 -1 0
0 7 0 1
0 18 -1 0
0 2 0 10
1
end_operator
begin_operator
stack b5 b7
0
4
0 6 -1 0
0 15 0 1
0 18 -1 0
0 2 0 11
1
end_operator
begin_operator
stack b5 b8
0
4
0 6 -1 0
0 16 0 1
0 18 -1 0
0 2 0 12
1
end_operator
begin_operator
stack b5 b9
0
4
0 6 -1 0
0 17 0 1
0 18 -1 0
0 2 0 13
1
end_operator
begin_operator
stack b6 b1
0
4
0 4 0 1
0 7 -1 0
0 18 -1 0
0 3 0 1
1
end_operator
begin_operator
stack b6 b10
0
4
0 8 0 1
0 7 -1 0
0 18 -1 0
0 3 0 2
1
end_operator
begin_operator
stack b6 b11
0
4
0 9 0 1
0 7 -1 0
0 18 -1 0
0 3 0 3
1
end_operator
begin_operator
stack b6 b12
0
4
0 10 0 1
0 7 -1 0
0 18 -1 0
0 3 0 4
1
end_operator
begin_operator
stack b6 b13
0
4
0 11 0 1
0 7 -1 0
0 18 -1 0
0 3 0 5
1
end_operator
begin_operator
stack b6 b14
0
4
0 12 0 1
0 7 -1 0
0 18 -1 0
0 3 0 6
1
end_operator
begin_operator
stack b6 b2
0
4
0 13 0 1
0 7 -1 0
0 18 -1 0
0 3 0 7
1
end_operator
begin_operator
stack b6 b3
0
4
0 5 0 1
0 7 -1 0
0 18 -1 0
0 3 0 8
1
end_operator
begin_operator
stack b6 b4
0
4
0 14 0 1
0 7 -1 0
0 18 -1 0
0 3 0 9
1
end_operator
begin_operator
stack b6 b5
0
4
0 6 0 1
0 7 -1 0
0 18 -1 0
0 3 0 10
1
end_operator
begin_operator
stack b6 b7
0
4
0 7 -1 0
0 15 0 1
0 18 -1 0
0 3 0 11
1
end_operator
begin_operator
stack b6 b8
0
4
0 7 -1 0
0 16 0 1
0 18 -1 0
0 3 0 12
1
end_operator
begin_operator
stack b6 b9
0
4
0 7 -1 0
0 17 0 1
0 18 -1 0
0 3 0 13
1
end_operator
begin_operator
stack b7 b1
0
4
0 4 0 1
0 15 -1 0
0 18 -1 0
0 26 0 1
1
end_operator
begin_operator
stack b7 b10
0
4
0 8 0 1
0 15 -1 0
0 18 -1 0
0 26 0 2
1
end_operator
begin_operator
stack b7 b11
0
4
0 9 0 1
0 15 -1 0
0 18 -1 0
0 26 0 3
1
end_operator
begin_operator
stack b7 b12
0
4
0 10 0 1
0 15 -1 0
0 18 -1 0
0 26 0 4
1
end_operator
begin_operator
stack b7 b13
0
4
0 11 0 1
0 15 -1 0
0 18 -1 0
0 26 0 5
1
end_operator
begin_operator
stack b7 b14
0
4
0 12 0 1
0 15 -1 0
0 18 -1 0
0 26 0 6
1
end_operator
begin_operator
stack b7 b2
0
4
0 13 0 1
0 15 -1 0
0 18 -1 0
0 26 0 7
1
end_operator
begin_operator
stack b7 b3
0
4
0 5 0 1
0 15 -1 0
0 18 -1 0
0 26 0 8
1
end_operator
begin_operator
stack b7 b4
0
4
0 14 0 1
0 15 -1 0
0 18 -1 0
0 26 0 9
1
end_operator
begin_operator
stack b7 b5
0
4
0 6 0 1
0 15 -1 0
0 18 -1 0
0 26 0 10
1
end_operator
begin_operator
stack b7 b6
0
4
0 7 0 1
0 15 -1 0
0 18 -1 0
0 26 0 11
1
end_operator
begin_operator
stack b7 b8
0
4
0 15 -1 0
0 16 0 1
0 18 -1 0
0 26 0 12
1
end_operator
begin_operator
stack b7 b9
0
4
0 15 -1 0
0 17 0 1
0 18 -1 0
0 26 0 13
1
end_operator
begin_operator
stack b8 b1
0
4
0 4 0 1
0 16 -1 0
0 18 -1 0
0 27 0 1
1
end_operator
begin_operator
stack b8 b10
0
4
0 8 0 1
0 16 -1 0
0 18 -1 0
0 27 0 2
1
end_operator
begin_operator
stack b8 b11
0
4
0 9 0 1
0 16 -1 0
0 18 -1 0
0 27 0 3
1
end_operator
begin_operator
stack b8 b12
0
4
0 10 0 1
0 16 -1 0
0 18 -1 0
0 27 0 4
1
end_operator
begin_operator
stack b8 b13
0
4
0 11 0 1
0 16 -1 0
0 18 -1 0
0 27 0 5
1
end_operator
begin_operator
stack b8 b14
0
4
0 12 0 1
0 16 -1 0
0 18 -1 0
0 27 0 6
1
end_operator
begin_operator
stack b8 b2
0
4
0 13 0 1
0 16 -1 0
0 18 -1 0
0 27 0 7
1
end_operator
begin_operator
stack b8 b3
0
4
0 5 0 1
0 16 -1 0
0 18 -1 0
0 27 0 8
1
end_operator
begin_operator
stack b8 b4
0
4
0 14 0 1
0 16 -1 0
0 18 -1 0
0 27 0 9
1
end_operator
begin_operator
stack b8 b5
0
4
0 6 0 1
0 16 -1 0
0 18 -1 0
0 27 0 10
1
end_operator
begin_operator
stack b8 b6
0
4
0 7 0 1
0 16 -1 0
0 18 -1 0
0 27 0 11
1
end_operator
begin_operator
stack b8 b7
0
4
0 15 0 1
0 16 -1 0
0 18 -1 0
0 27 0 12
1
end_operator
begin_operator
stack b8 b9
0
4
0 16 -1 0
0 17 0 1
0 18 -1 0
0 27 0 13
1
end_operator
begin_operator
stack b9 b1
0
4
0 4 0 1
0 17 -1 0
0 18 -1 0
0 28 0 1
1
end_operator
begin_operator
stack b9 b10
0
4
0 8 0 1
0 17 -1 0
0 18 -1 0
0 28 0 2
1
end_operator
begin_operator
stack b9 b11
0
4
0 9 0 1
0 17 -1 0
0 18 -1 0
0 28 0 3
1
end_operator
begin_operator
stack b9 b12
0
4
0 10 0 1
0 17 -1 0
0 18 -1 0
0 28 0 4
1
end_operator
begin_operator
stack b9 b13
0
4
0 11 0 1
0 17 -1 0
0 18 -1 0
0 28 0 5
1
end_operator
begin_operator
stack b9 b14
0
4
0 12 0 1
0 17 -1 0
0 18 -1 0
0 28 0 6
1
end_operator
begin_operator
stack b9 b2
0
4
0 13 0 1
0 17 -1 0
0 18 -1 0
0 28 0 7
1
end_operator
begin_operator
stack b9 b3
0
4
0 5 0 1
0 17 -1 0
0 18 -1 0
0 28 0 8
1
end_operator
begin_operator
stack b9 b4
0
4
0 14 0 1
0 17 -1 0
0 18 -1 0
0 28 0 9
1
end_operator
begin_operator
stack b9 b5
0
4
0 6 0 1
0 17 -1 0
0 18 -1 0
0 28 0 10
1
end_operator
begin_operator
stack b9 b6
0
4
0 7 0 1
0 17 -1 0
0 18 -1 0
0 28 0 11
1
end_operator
begin_operator
stack b9 b7
0
4
0 15 0 1
0 17 -1 0
0 18 -1 0
0 28 0 12
1
end_operator
begin_operator
stack b9 b8
0
4
0 16 0 1
0 17 -1 0
0 18 -1 0
0 28 0 13
1
end_operator
begin_operator
unstack b1 b10
0
4
0 4 0 1
0 8 -1 0
0 18 0 1
0 0 1 0
1
end_operator
begin_operator
unstack b1 b11
0
4
0 4 0 1
0 9 -1 0
0 18 0 1
0 0 2 0
1
end_operator
begin_operator
unstack b1 b12
0
4
0 4 0 1
0 10 -1 0
0 18 0 1
0 0 3 0
1
end_operator
begin_operator
unstack b1 b13
0
4
0 4 0 1
0 11 -1 0
0 18 0 1
0 0 4 0
1
end_operator
begin_operator
unstack b1 b14
0
4
0 4 0 1
0 12 -1 0
0 18 0 1
0 0 5 0
1
end_operator
begin_operator
unstack b1 b2
0
4
0 4 0 1
0 13 -1 0
0 18 0 1
0 0 6 0
1
end_operator
begin_operator
unstack b1 b3
0
4
0 4 0 1
0 5 -1 0
0 18 0 1
0 0 7 0
1
end_operator
begin_operator
unstack b1 b4
0
4
0 4 0 1
0 14 -1 0
0 18 0 1
0 0 8 0
1
end_operator
begin_operator
unstack b1 b5
0
4
0 4 0 1
0 6 -1 0
0 18 0 1
0 0 9 0
1
end_operator
begin_operator
unstack b1 b6
0
4
0 4 0 1
0 7 -1 0
0 18 0 1
0 0 10 0
1
end_operator
begin_operator
unstack b1 b7
0
4
0 4 0 1
0 15 -1 0
0 18 0 1
0 0 11 0
1
end_operator
begin_operator
unstack b1 b8
0
4
0 4 0 1
0 16 -1 0
0 18 0 1
0 0 12 0
1
end_operator
begin_operator
unstack b1 b9
0
4
0 4 0 1
0 17 -1 0
0 18 0 1
0 0 13 0
1
end_operator
begin_operator
unstack b10 b1
0
4
0 4 -1 0
0 8 0 1
0 18 0 1
0 19 1 0
1
end_operator
begin_operator
unstack b10 b11
0
4
0 8 0 1
0 9 -1 0
0 18 0 1
0 19 2 0
1
end_operator
begin_operator
unstack b10 b12
0
4
0 8 0 1
0 10 -1 0
0 18 0 1
0 19 3 0
1
end_operator
begin_operator
unstack b10 b13
0
4
0 8 0 1
0 11 -1 0
0 18 0 1
0 19 4 0
1
end_operator
begin_operator
unstack b10 b14
0
4
0 8 0 1
0 12 -1 0
0 18 0 1
0 19 5 0
1
end_operator
begin_operator
unstack b10 b2
0
4
0 8 0 1
0 13 -1 0
0 18 0 1
0 19 6 0
1
end_operator
begin_operator
unstack b10 b3
0
4
0 8 0 1
0 5 -1 0
0 18 0 1
0 19 7 0
1
end_operator
begin_operator
unstack b10 b4
0
4
0 8 0 1
0 14 -1 0
0 18 0 1
0 19 8 0
1
end_operator
begin_operator
unstack b10 b5
0
4
0 8 0 1
0 6 -1 0
0 18 0 1
0 19 9 0
1
end_operator
begin_operator
unstack b10 b6
0
4
0 8 0 1
0 7 -1 0
0 18 0 1
0 19 10 0
1
end_operator
begin_operator
unstack b10 b7
0
4
0 8 0 1
0 15 -1 0
0 18 0 1
0 19 11 0
1
end_operator
begin_operator
unstack b10 b8
0
4
0 8 0 1
0 16 -1 0
0 18 0 1
0 19 12 0
1
end_operator
begin_operator
unstack b10 b9
0
4
0 8 0 1
0 17 -1 0
0 18 0 1
0 19 13 0
1
end_operator
begin_operator
unstack b11 b1
0
4
0 4 -1 0
0 9 0 1
0 18 0 1
0 20 1 0
1
end_operator
begin_operator
unstack b11 b10
0
4
0 8 -1 0
0 9 0 1
0 18 0 1
0 20 2 0
1
end_operator
begin_operator
unstack b11 b12
0
4
0 9 0 1
0 10 -1 0
0 18 0 1
0 20 3 0
1
end_operator
begin_operator
unstack b11 b13
0
4
0 9 0 1
0 11 -1 0
0 18 0 1
0 20 4 0
1
end_operator
begin_operator
unstack b11 b14
0
4
0 9 0 1
0 12 -1 0
0 18 0 1
0 20 5 0
1
end_operator
begin_operator
unstack b11 b2
0
4
0 9 0 1
0 13 -1 0
0 18 0 1
0 20 6 0
1
end_operator
begin_operator
unstack b11 b3
0
4
0 9 0 1
0 5 -1 0
0 18 0 1
0 20 7 0
1
end_operator
begin_operator
unstack b11 b4
0
4
0 9 0 1
0 14 -1 0
0 18 0 1
0 20 8 0
1
end_operator
begin_operator
unstack b11 b5
0
4
0 9 0 1
0 6 -1 0
0 18 0 1
0 20 9 0
1
end_operator
begin_operator
unstack b11 b6
0
4
0 9 0 1
0 7 -1 0
0 18 0 1
0 20 10 0
1
end_operator
begin_operator
unstack b11 b7
0
4
0 9 0 1
0 15 -1 0
0 18 0 1
0 20 11 0
1
end_operator
begin_operator
unstack b11 b8
0
4
0 9 0 1
0 16 -1 0
0 18 0 1
0 20 12 0
1
end_operator
begin_operator
unstack b11 b9
0
4
0 9 0 1
0 17 -1 0
0 18 0 1
0 20 13 0
1
end_operator
begin_operator
unstack b12 b1
0
4
0 4 -1 0
0 10 0 1
0 18 0 1
0 21 1 0
1
end_operator
begin_operator
unstack b12 b10
0
4
0 8 -1 0
0 10 0 1
0 18 0 1
0 21 2 0
1
end_operator
begin_operator
unstack b12 b11
0
4
0 9 -1 0
0 10 0 1
0 18 0 1
0 21 3 0
1
end_operator
begin_operator
unstack b12 b13
0
4
0 10 0 1
0 11 -1 0
0 18 0 1
0 21 4 0
1
end_operator
begin_operator
unstack b12 b14
0
4
0 10 0 1
0 12 -1 0
0 18 0 1
0 21 5 0
1
end_operator
begin_operator
unstack b12 b2
0
4
0 10 0 1
0 13 -1 0
0 18 0 1
0 21 6 0
1
end_operator
begin_operator
unstack b12 b3
0
4
0 10 0 1
0 5 -1 0
0 18 0 1
0 21 7 0
1
end_operator
begin_operator
unstack b12 b4
0
4
0 10 0 1
0 14 -1 0
0 18 0 1
0 21 8 0
1
end_operator
begin_operator
unstack b12 b5
0
4
0 10 0 1
0 6 -1 0
0 18 0 1
0 21 9 0
1
end_operator
begin_operator
unstack b12 b6
0
4
0 10 0 1
0 7 -1 0
0 18 0 1
0 21 10 0
1
end_operator
begin_operator
unstack b12 b7
0
4
0 10 0 1
0 15 -1 0
0 18 0 1
0 21 11 0
1
end_operator
begin_operator
unstack b12 b8
0
4
0 10 0 1
0 16 -1 0
0 18 0 1
0 21 12 0
1
end_operator
begin_operator
unstack b12 b9
0
4
0 10 0 1
0 17 -1 0
0 18 0 1
0 21 13 0
1
end_operator
begin_operator
unstack b13 b1
0
4
0 4 -1 0
0 11 0 1
0 18 0 1
0 22 1 0
1
end_operator
begin_operator
unstack b13 b10
0
4
0 8 -1 0
0 11 0 1
0 18 0 1
0 22 2 0
1
end_operator
begin_operator
unstack b13 b11
0
4
0 9 -1 0
0 11 0 1
0 18 0 1
0 22 3 0
1
end_operator
begin_operator
unstack b13 b12
0
4
0 10 -1 0
0 11 0 1
0 18 0 1
0 22 4 0
1
end_operator
begin_operator
unstack b13 b14
0
4
0 11 0 1
0 12 -1 0
0 18 0 1
0 22 5 0
1
end_operator
begin_operator
unstack b13 b2
0
4
0 11 0 1
0 13 -1 0
0 18 0 1
0 22 6 0
1
end_operator
begin_operator
unstack b13 b3
0
4
0 11 0 1
0 5 -1 0
0 18 0 1
0 22 7 0
1
end_operator
begin_operator
unstack b13 b4
0
4
0 11 0 1
0 14 -1 0
0 18 0 1
0 22 8 0
1
end_operator
begin_operator
unstack b13 b5
0
4
0 11 0 1
0 6 -1 0
0 18 0 1
0 22 9 0
1
end_operator
begin_operator
unstack b13 b6
0
4
0 11 0 1
0 7 -1 0
0 18 0 1
0 22 10 0
1
end_operator
begin_operator
unstack b13 b7
0
4
0 11 0 1
0 15 -1 0
0 18 0 1
0 22 11 0
1
end_operator
begin_operator
unstack b13 b8
0
4
0 11 0 1
0 16 -1 0
0 18 0 1
0 22 12 0
1
end_operator
begin_operator
unstack b13 b9
0
4
0 11 0 1
0 17 -1 0
0 18 0 1
0 22 13 0
1
end_operator
begin_operator
unstack b14 b1
0
4
0 4 -1 0
0 12 0 1
0 18 0 1
0 23 1 0
1
end_operator
begin_operator
unstack b14 b10
0
4
0 8 -1 0
0 12 0 1
0 18 0 1
0 23 2 0
1
end_operator
begin_operator
unstack b14 b11
0
4
0 9 -1 0
0 12 0 1
0 18 0 1
0 23 3 0
1
end_operator
begin_operator
unstack b14 b12
0
4
0 10 -1 0
0 12 0 1
0 18 0 1
0 23 4 0
1
end_operator
begin_operator
unstack b14 b13
0
4
0 11 -1 0
0 12 0 1
0 18 0 1
0 23 5 0
1
end_operator
begin_operator
unstack b14 b2
0
4
0 12 0 1
0 13 -1 0
0 18 0 1
0 23 6 0
1
end_operator
begin_operator
unstack b14 b3
0
4
0 12 0 1
0 5 -1 0
0 18 0 1
0 23 7 0
1
end_operator
begin_operator
unstack b14 b4
0
4
0 12 0 1
0 14 -1 0
0 18 0 1
0 23 8 0
1
end_operator
begin_operator
unstack b14 b5
0
4
0 12 0 1
0 6 -1 0
0 18 0 1
0 23 9 0
1
end_operator
begin_operator
unstack b14 b6
0
4
0 12 0 1
0 7 -1 0
0 18 0 1
0 23 10 0
1
end_operator
begin_operator
unstack b14 b7
0
4
0 12 0 1
0 15 -1 0
0 18 0 1
0 23 11 0
1
end_operator
begin_operator
unstack b14 b8
0
4
0 12 0 1
0 16 -1 0
0 18 0 1
0 23 12 0
1
end_operator
begin_operator
unstack b14 b9
0
4
0 12 0 1
0 17 -1 0
0 18 0 1
0 23 13 0
1
end_operator
begin_operator
unstack b2 b1
0
4
0 4 -1 0
0 13 0 1
0 18 0 1
0 24 1 0
1
end_operator
begin_operator
unstack b2 b10
0
4
0 8 -1 0
0 13 0 1
0 18 0 1
0 24 2 0
1
end_operator
begin_operator
unstack b2 b11
0
4
0 9 -1 0
0 13 0 1
0 18 0 1
0 24 3 0
1
end_operator
begin_operator
unstack b2 b12
0
4
0 10 -1 0
0 13 0 1
0 18 0 1
0 24 4 0
1
end_operator
begin_operator
unstack b2 b13
0
4
0 11 -1 0
0 13 0 1
0 18 0 1
0 24 5 0
1
end_operator
begin_operator
unstack b2 b14
0
4
0 12 -1 0
0 13 0 1
0 18 0 1
0 24 6 0
1
end_operator
begin_operator
unstack b2 b3
0
4
0 13 0 1
0 5 -1 0
0 18 0 1
0 24 7 0
1
end_operator
begin_operator
unstack b2 b4
0
4
0 13 0 1
0 14 -1 0
0 18 0 1
0 24 8 0
1
end_operator
begin_operator
unstack b2 b5
0
4
0 13 0 1
0 6 -1 0
0 18 0 1
0 24 9 0
1
end_operator
begin_operator
unstack b2 b6
0
4
0 13 0 1
0 7 -1 0
0 18 0 1
0 24 10 0
1
end_operator
begin_operator
unstack b2 b7
0
4
0 13 0 1
0 15 -1 0
0 18 0 1
0 24 11 0
1
end_operator
begin_operator
unstack b2 b8
0
4
0 13 0 1
0 16 -1 0
0 18 0 1
0 24 12 0
1
end_operator
begin_operator
unstack b2 b9
0
4
0 13 0 1
0 17 -1 0
0 18 0 1
0 24 13 0
1
end_operator
begin_operator
unstack b3 b1
0
4
0 4 -1 0
0 5 0 1
0 18 0 1
0 1 1 0
1
end_operator
begin_operator
unstack b3 b10
0
4
0 8 -1 0
0 5 0 1
0 18 0 1
0 1 2 0
1
end_operator
begin_operator
unstack b3 b11
0
4
0 9 -1 0
0 5 0 1
0 18 0 1
0 1 3 0
1
end_operator
begin_operator
unstack b3 b12
0
4
0 10 -1 0
0 5 0 1
0 18 0 1
0 1 4 0
1
end_operator
begin_operator
unstack b3 b13
0
4
0 11 -1 0
0 5 0 1
0 18 0 1
0 1 5 0
1
end_operator
begin_operator
unstack b3 b14
0
4
0 12 -1 0
0 5 0 1
0 18 0 1
0 1 6 0
1
end_operator
begin_operator
unstack b3 b2
0
4
0 13 -1 0
0 5 0 1
0 18 0 1
0 1 7 0
1
end_operator
begin_operator
unstack b3 b4
0
4
0 5 0 1
0 14 -1 0
0 18 0 1
0 1 8 0
1
end_operator
begin_operator
unstack b3 b5
0
4
0 5 0 1
0 6 -1 0
0 18 0 1
0 1 9 0
1
end_operator
begin_operator
unstack b3 b6
0
4
0 5 0 1
0 7 -1 0
0 18 0 1
0 1 10 0
1
end_operator
begin_operator
unstack b3 b7
0
4
0 5 0 1
0 15 -1 0
0 18 0 1
0 1 11 0
1
end_operator
begin_operator
unstack b3 b8
0
4
0 5 0 1
0 16 -1 0
0 18 0 1
0 1 12 0
1
end_operator
begin_operator
unstack b3 b9
0
4
0 5 0 1
0 17 -1 0
0 18 0 1
0 1 13 0
1
end_operator
begin_operator
unstack b4 b1
0
4
0 4 -1 0
0 14 0 1
0 18 0 1
0 25 1 0
1
end_operator
begin_operator
unstack b4 b10
0
4
0 8 -1 0
0 14 0 1
0 18 0 1
0 25 2 0
1
end_operator
begin_operator
unstack b4 b11
0
4
0 9 -1 0
0 14 0 1
0 18 0 1
0 25 3 0
1
end_operator
begin_operator
unstack b4 b12
0
4
0 10 -1 0
0 14 0 1
0 18 0 1
0 25 4 0
1
end_operator
begin_operator
unstack b4 b13
0
4
0 11 -1 0
0 14 0 1
0 18 0 1
0 25 5 0
1
end_operator
begin_operator
unstack b4 b14
0
4
0 12 -1 0
0 14 0 1
0 18 0 1
0 25 6 0
1
end_operator
begin_operator
unstack b4 b2
0
4
0 13 -1 0
0 14 0 1
0 18 0 1
0 25 7 0
1
end_operator
begin_operator
unstack b4 b3
0
4
0 5 -1 0
0 14 0 1
0 18 0 1
0 25 8 0
1
end_operator
begin_operator
unstack b4 b5
0
4
0 14 0 1
0 6 -1 0
0 18 0 1
0 25 9 0
1
end_operator
begin_operator
unstack b4 b6
0
4
0 14 0 1
0 7 -1 0
0 18 0 1
0 25 10 0
1
end_operator
begin_operator
unstack b4 b7
0
4
0 14 0 1
0 15 -1 0
0 18 0 1
0 25 11 0
1
end_operator
begin_operator
unstack b4 b8
0
4
0 14 0 1
0 16 -1 0
0 18 0 1
0 25 12 0
1
end_operator
begin_operator
unstack b4 b9
0
4
0 14 0 1
0 17 -1 0
0 18 0 1
0 25 13 0
1
end_operator
begin_operator
unstack b5 b1
0
4
0 4 -1 0
0 6 0 1
0 18 0 1
0 2 1 0
1
end_operator
begin_operator
unstack b5 b10
0
4
0 8 -1 0
0 6 0 1
0 18 0 1
0 2 2 0
1
end_operator
begin_operator
unstack b5 b11
0
4
0 9 -1 0
0 6 0 1
0 18 0 1
0 2 3 0
1
end_operator
begin_operator
unstack b5 b12
0
4
0 10 -1 0
0 6 0 1
0 18 0 1
0 2 4 0
1
end_operator
begin_operator
unstack b5 b13
0
4
0 11 -1 0
0 6 0 1
0 18 0 1
0 2 5 0
1
end_operator
begin_operator
unstack b5 b14
0
4
0 12 -1 0
0 6 0 1
0 18 0 1
0 2 6 0
1
end_operator
begin_operator
unstack b5 b2
0
4
0 13 -1 0
0 6 0 1
0 18 0 1
0 2 7 0
1
end_operator
begin_operator
unstack b5 b3
0
4
0 5 -1 0
0 6 0 1
0 18 0 1
0 2 8 0
1
end_operator
begin_operator
unstack b5 b4
0
4
0 14 -1 0
0 6 0 1
0 18 0 1
0 2 9 0
1
end_operator
begin_operator
unstack b5 b6
0
4
0 6 0 1
0 7 -1 0
0 18 0 1
0 2 10 0
1
end_operator
begin_operator
unstack b5 b7
0
4
0 6 0 1
0 15 -1 0
0 18 0 1
0 2 11 0
1
end_operator
begin_operator
unstack b5 b8
0
4
0 6 0 1
0 16 -1 0
0 18 0 1
0 2 12 0
1
end_operator
begin_operator
unstack b5 b9
0
4
0 6 0 1
0 17 -1 0
0 18 0 1
0 2 13 0
1
end_operator
begin_operator
unstack b6 b1
0
4
0 4 -1 0
0 7 0 1
0 18 0 1
0 3 1 0
1
end_operator
begin_operator
unstack b6 b10
0
4
0 8 -1 0
0 7 0 1
0 18 0 1
0 3 2 0
1
end_operator
begin_operator
unstack b6 b11
0
4
0 9 -1 0
0 7 0 1
0 18 0 1
0 3 3 0
1
end_operator
begin_operator
unstack b6 b12
0
4
0 10 -1 0
0 7 0 1
0 18 0 1
0 3 4 0
1
end_operator
begin_operator
unstack b6 b13
0
4
0 11 -1 0
0 7 0 1
0 18 0 1
0 3 5 0
1
end_operator
begin_operator
unstack b6 b14
0
4
0 12 -1 0
0 7 0 1
0 18 0 1
0 3 6 0
1
end_operator
begin_operator
unstack b6 b2
0
4
0 13 -1 0
0 7 0 1
0 18 0 1
0 3 7 0
1
end_operator
begin_operator
unstack b6 b3
0
4
0 5 -1 0
0 7 0 1
0 18 0 1
0 3 8 0
1
end_operator
begin_operator
unstack b6 b4
0
4
0 14 -1 0
0 7 0 1
0 18 0 1
0 3 9 0
1
end_operator
begin_operator
unstack b6 b5
0
4
0 6 -1 0
0 7 0 1
0 18 0 1
0 3 10 0
1
end_operator
begin_operator
unstack b6 b7
0
4
0 7 0 1
0 15 -1 0
0 18 0 1
0 3 11 0
1
end_operator
begin_operator
unstack b6 b8
0
4
0 7 0 1
0 16 -1 0
0 18 0 1
0 3 12 0
1
end_operator
begin_operator
unstack b6 b9
0
4
0 7 0 1
0 17 -1 0
0 18 0 1
0 3 13 0
1
end_operator
begin_operator
unstack b7 b1
0
4
0 4 -1 0
0 15 0 1
0 18 0 1
0 26 1 0
1
end_operator
begin_operator
unstack b7 b10
0
4
0 8 -1 0
0 15 0 1
0 18 0 1
0 26 2 0
1
end_operator
begin_operator
unstack b7 b11
0
4
0 9 -1 0
0 15 0 1
0 18 0 1
0 26 3 0
1
end_operator
begin_operator
unstack b7 b12
0
4
0 10 -1 0
0 15 0 1
0 18 0 1
0 26 4 0
1
end_operator
begin_operator
unstack b7 b13
0
4
0 11 -1 0
0 15 0 1
0 18 0 1
0 26 5 0
1
end_operator
begin_operator
unstack b7 b14
0
4
0 12 -1 0
0 15 0 1
0 18 0 1
0 26 6 0
1
end_operator
begin_operator
unstack b7 b2
0
4
0 13 -1 0
0 15 0 1
0 18 0 1
0 26 7 0
1
end_operator
begin_operator
unstack b7 b3
0
4
0 5 -1 0
0 15 0 1
0 18 0 1
0 26 8 0
1
end_operator
begin_operator
unstack b7 b4
0
4
0 14 -1 0
0 15 0 1
0 18 0 1
0 26 9 0
1
end_operator
begin_operator
unstack b7 b5
0
4
0 6 -1 0
0 15 0 1
0 18 0 1
0 26 10 0
1
end_operator
begin_operator
unstack b7 b6
0
4
0 7 -1 0
0 15 0 1
0 18 0 1
0 26 11 0
1
end_operator
begin_operator
unstack b7 b8
0
4
0 15 0 1
0 16 -1 0
0 18 0 1
0 26 12 0
1
end_operator
begin_operator
unstack b7 b9
0
4
0 15 0 1
0 17 -1 0
0 18 0 1
0 26 13 0
1
end_operator
begin_operator
unstack b8 b1
0
4
0 4 -1 0
0 16 0 1
0 18 0 1
0 27 1 0
1
end_operator
begin_operator
unstack b8 b10
0
4
0 8 -1 0
0 16 0 1
0 18 0 1
0 27 2 0
1
end_operator
begin_operator
unstack b8 b11
0
4
0 9 -1 0
0 16 0 1
0 18 0 1
0 27 3 0
1
end_operator
begin_operator
unstack b8 b12
0
4
0 10 -1 0
0 16 0 1
0 18 0 1
0 27 4 0
1
end_operator
begin_operator
unstack b8 b13
0
4
0 11 -1 0
0 16 0 1
0 18 0 1
0 27 5 0
1
end_operator
begin_operator
unstack b8 b14
0
4
0 12 -1 0
0 16 0 1
0 18 0 1
0 27 6 0
1
end_operator
begin_operator
unstack b8 b2
0
4
0 13 -1 0
0 16 0 1
0 18 0 1
0 27 7 0
1
end_operator
begin_operator
unstack b8 b3
0
4
0 5 -1 0
0 16 0 1
0 18 0 1
0 27 8 0
1
end_operator
begin_operator
unstack b8 b4
0
4
0 14 -1 0
0 16 0 1
0 18 0 1
0 27 9 0
1
end_operator
begin_operator
unstack b8 b5
0
4
0 6 -1 0
0 16 0 1
0 18 0 1
0 27 10 0
1
end_operator
begin_operator
unstack b8 b6
0
4
0 7 -1 0
0 16 0 1
0 18 0 1
0 27 11 0
1
end_operator
begin_operator
unstack b8 b7
0
4
0 15 -1 0
0 16 0 1
0 18 0 1
0 27 12 0
1
end_operator
begin_operator
unstack b8 b9
0
4
0 16 0 1
0 17 -1 0
0 18 0 1
0 27 13 0
1
end_operator
begin_operator
unstack b9 b1
0
4
0 4 -1 0
0 17 0 1
0 18 0 1
0 28 1 0
1
end_operator
begin_operator
unstack b9 b10
0
4
0 8 -1 0
0 17 0 1
0 18 0 1
0 28 2 0
1
end_operator
begin_operator
unstack b9 b11
0
4
0 9 -1 0
0 17 0 1
0 18 0 1
0 28 3 0
1
end_operator
begin_operator
unstack b9 b12
0
4
0 10 -1 0
0 17 0 1
0 18 0 1
0 28 4 0
1
end_operator
begin_operator
unstack b9 b13
0
4
0 11 -1 0
0 17 0 1
0 18 0 1
0 28 5 0
1
end_operator
begin_operator
unstack b9 b14
0
4
0 12 -1 0
0 17 0 1
0 18 0 1
0 28 6 0
1
end_operator
begin_operator
unstack b9 b2
0
4
0 13 -1 0
0 17 0 1
0 18 0 1
0 28 7 0
1
end_operator
begin_operator
unstack b9 b3
0
4
0 5 -1 0
0 17 0 1
0 18 0 1
0 28 8 0
1
end_operator
begin_operator
unstack b9 b4
0
4
0 14 -1 0
0 17 0 1
0 18 0 1
0 28 9 0
1
end_operator
begin_operator
unstack b9 b5
0
4
0 6 -1 0
0 17 0 1
0 18 0 1
0 28 10 0
1
end_operator
begin_operator
unstack b9 b6
0
4
0 7 -1 0
0 17 0 1
0 18 0 1
0 28 11 0
1
end_operator
begin_operator
unstack b9 b7
0
4
0 15 -1 0
0 17 0 1
0 18 0 1
0 28 12 0
1
end_operator
begin_operator
unstack b9 b8
0
4
0 16 -1 0
0 17 0 1
0 18 0 1
0 28 13 0
1
end_operator
0
