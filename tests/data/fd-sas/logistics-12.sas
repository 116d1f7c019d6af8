begin_version
3
end_version
begin_metric
0
end_metric
18
begin_variable
var0
-1
3
Atom at(t4, c4-ap)
Atom at(t4, c4-l1)
Atom at(t4, c4-l2)
end_variable
begin_variable
var1
-1
3
Atom at(t3, c3-ap)
Atom at(t3, c3-l1)
Atom at(t3, c3-l2)
end_variable
begin_variable
var2
-1
3
Atom at(t2, c2-ap)
Atom at(t2, c2-l1)
Atom at(t2, c2-l2)
end_variable
begin_variable
var3
-1
3
Atom at(t1, c1-ap)
Atom at(t1, c1-l1)
Atom at(t1, c1-l2)
end_variable
begin_variable
var4
-1
4
Atom at(a2, c1-ap)
Atom at(a2, c2-ap)
Atom at(a2, c3-ap)
Atom at(a2, c4-ap)
end_variable
begin_variable
var5
-1
4
Atom at(a1, c1-ap)
Atom at(a1, c2-ap)
Atom at(a1, c3-ap)
Atom at(a1, c4-ap)
end_variable
begin_variable
var6
-1
18
Atom at(p9, c1-ap)
Atom at(p9, c1-l1)
Atom at(p9, c1-l2)
Atom at(p9, c2-ap)
Atom at(p9, c2-l1)
Atom at(p9, c2-l2)
Atom at(p9, c3-ap)
Atom at(p9, c3-l1)
Atom at(p9, c3-l2)
Atom at(p9, c4-ap)
Atom at(p9, c4-l1)
Atom at(p9, c4-l2)
Atom in(p9, a1)
Atom in(p9, a2)
Atom in(p9, t1)
Atom in(p9, t2)
Atom in(p9, t3)
Atom in(p9, t4)
end_variable
begin_variable
var7
-1
18
Atom at(p8, c1-ap)
Atom at(p8, c1-l1)
Atom at(p8, c1-l2)
Atom at(p8, c2-ap)
Atom at(p8, c2-l1)
Atom at(p8, c2-l2)
Atom at(p8, c3-ap)
Atom at(p8, c3-l1)
Atom at(p8, c3-l2)
Atom at(p8, c4-ap)
Atom at(p8, c4-l1)
Atom at(p8, c4-l2)
Atom in(p8, a1)
Atom in(p8, a2)
Atom in(p8, t1)
Atom in(p8, t2)
Atom in(p8, t3)
Atom in(p8, t4)
end_variable
begin_variable
var8
-1
18
Atom at(p7, c1-ap)
Atom at(p7, c1-l1)
Atom at(p7, c1-l2)
Atom at(p7, c2-ap)
Atom at(p7, c2-l1)
Atom at(p7, c2-l2)
Atom at(p7, c3-ap)
Atom at(p7, c3-l1)
Atom at(p7, c3-l2)
Atom at(p7, c4-ap)
Atom at(p7, c4-l1)
Atom at(p7, c4-l2)
Atom in(p7, a1)
Atom in(p7, a2)
Atom in(p7, t1)
Atom in(p7, t2)
Atom in(p7, t3)
Atom in(p7, t4)
end_variable
begin_variable
var9
-1
18
Atom at(p6, c1-ap)
Atom at(p6, c1-l1)
Atom at(p6, c1-l2)
Atom at(p6, c2-ap)
Atom at(p6, c2-l1)
Atom at(p6, c2-l2)
Atom at(p6, c3-ap)
Atom at(p6, c3-l1)
Atom at(p6, c3-l2)
Atom at(p6, c4-ap)
Atom at(p6, c4-l1)
Atom at(p6, c4-l2)
Atom in(p6, a1)
Atom in(p6, a2)
Atom in(p6, t1)
Atom in(p6, t2)
Atom in(p6, t3)
Atom in(p6, t4)
end_variable
begin_variable
var10
-1
18
Atom at(p5, c1-ap)
Atom at(p5, c1-l1)
Atom at(p5, c1-l2)
Atom at(p5, c2-ap)
Atom at(p5, c2-l1)
Atom at(p5, c2-l2)
Atom at(p5, c3-ap)
Atom at(p5, c3-l1)
Atom at(p5, c3-l2)
Atom at(p5, c4-ap)
Atom at(p5, c4-l1)
Atom at(p5, c4-l2)
Atom in(p5, a1)
Atom in(p5, a2)
Atom in(p5, t1)
Atom in(p5, t2)
Atom in(p5, t3)
Atom in(p5, t4)
end_variable
begin_variable
var11
-1
18
Atom at(p4, c1-ap)
Atom at(p4, c1-l1)
Atom at(p4, c1-l2)
Atom at(p4, c2-ap)
Atom at(p4, c2-l1)
Atom at(p4, c2-l2)
Atom at(p4, c3-ap)
Atom at(p4, c3-l1)
Atom at(p4, c3-l2)
Atom at(p4, c4-ap)
Atom at(p4, c4-l1)
Atom at(p4, c4-l2)
Atom in(p4, a1)
Atom in(p4, a2)
Atom in(p4, t1)
Atom in(p4, t2)
Atom in(p4, t3)
Atom in(p4, t4)
end_variable
begin_variable
var12
-1
18
Atom at(p3, c1-ap)
Atom at(p3, c1-l1)
Atom at(p3, c1-l2)
Atom at(p3, c2-ap)
Atom at(p3, c2-l1)
Atom at(p3, c2-l2)
Atom at(p3, c3-ap)
Atom at(p3, c3-l1)
Atom at(p3, c3-l2)
Atom at(p3, c4-ap)
Atom at(p3, c4-l1)
Atom at(p3, c4-l2)
Atom in(p3, a1)
Atom in(p3, a2)
Atom in(p3, t1)
Atom in(p3, t2)
Atom in(p3, t3)
Atom in(p3, t4)
end_variable
begin_variable
var13
-1
18
Atom at(p2, c1-ap)
Atom at(p2, c1-l1)
Atom at(p2, c1-l2)
Atom at(p2, c2-ap)
Atom at(p2, c2-l1)
Atom at(p2, c2-l2)
Atom at(p2, c3-ap)
Atom at(p2, c3-l1)
Atom at(p2, c3-l2)
Atom at(p2, c4-ap)
Atom at(p2, c4-l1)
Atom at(p2, c4-l2)
Atom in(p2, a1)
Atom in(p2, a2)
Atom in(p2, t1)
Atom in(p2, t2)
Atom in(p2, t3)
Atom in(p2, t4)
end_variable
begin_variable
var14
-1
18
Atom at(p12, c1-ap)
Atom at(p12, c1-l1)
Atom at(p12, c1-l2)
Atom at(p12, c2-ap)
Atom at(p12, c2-l1)
Atom at(p12, c2-l2)
Atom at(p12, c3-ap)
Atom at(p12, c3-l1)
Atom at(p12, c3-l2)
Atom at(p12, c4-ap)
Atom at(p12, c4-l1)
Atom at(p12, c4-l2)
Atom in(p12, a1)
Atom in(p12, a2)
Atom in(p12, t1)
Atom in(p12, t2)
Atom in(p12, t3)
Atom in(p12, t4)
end_variable
begin_variable
var15
-1
18
Atom at(p11, c1-ap)
Atom at(p11, c1-l1)
Atom at(p11, c1-l2)
Atom at(p11, c2-ap)
Atom at(p11, c2-l1)
Atom at(p11, c2-l2)
Atom at(p11, c3-ap)
Atom at(p11, c3-l1)
Atom at(p11, c3-l2)
Atom at(p11, c4-ap)
Atom at(p11, c4-l1)
Atom at(p11, c4-l2)
Atom in(p11, a1)
Atom in(p11, a2)
Atom in(p11, t1)
Atom in(p11, t2)
Atom in(p11, t3)
Atom in(p11, t4)
end_variable
begin_variable
var16
-1
18
Atom at(p10, c1-ap)
Atom at(p10, c1-l1)
Atom at(p10, c1-l2)
Atom at(p10, c2-ap)
Atom at(p10, c2-l1)
Atom at(p10, c2-l2)
Atom at(p10, c3-ap)
Atom at(p10, c3-l1)
Atom at(p10, c3-l2)
Atom at(p10, c4-ap)
Atom at(p10, c4-l1)
Atom at(p10, c4-l2)
Atom in(p10, a1)
Atom in(p10, a2)
Atom in(p10, t1)
Atom in(p10, t2)
Atom in(p10, t3)
Atom in(p10, t4)
end_variable
begin_variable
var17
-1
18
Atom at(p1, c1-ap)
Atom at(p1, c1-l1)
Atom at(p1, c1-l2)
Atom at(p1, c2-ap)
Atom at(p1, c2-l1)
Atom at(p1, c2-l2)
Atom at(p1, c3-ap)
Atom at(p1, c3-l1)
Atom at(p1, c3-l2)
Atom at(p1, c4-ap)
Atom at(p1, c4-l1)
Atom at(p1, c4-l2)
Atom in(p1, a1)
Atom in(p1, a2)
Atom in(p1, t1)
Atom in(p1, t2)
Atom in(p1, t3)
Atom in(p1, t4)
end_variable
0
begin_state
2
2
1
1
0
0
8
10
2
6
8
7
3
8
2
10
11
7
end_state
begin_goal
12
6 6
7 2
8 3
9 10
10 7
11 8
12 11
13 3
14 9
15 1
16 0
17 4
end_goal
528
begin_operator
drive t1 c1-ap c1-l1 c1
0
1
0 3 0 1
1
end_operator
begin_operator
drive t1 c1-ap c1-l2 c1
0
1
0 3 0 2
1
end_operator
begin_operator
drive t1 c1-l1 c1-ap c1
0
1
0 3 1 0
1
end_operator
begin_operator
drive t1 c1-l1 c1-l2 c1
0
1
0 3 1 2
1
end_operator
begin_operator
drive t1 c1-l2 c1-ap c1
0
1
0 3 2 0
1
end_operator
begin_operator
drive t1 c1-l2 c1-l1 c1
0
1
0 3 2 1
1
end_operator
begin_operator
drive t2 c2-ap c2-l1 c2
0
1
0 2 0 1
1
end_operator
begin_operator
drive t2 c2-ap c2-l2 c2
0
1
0 2 0 2
1
end_operator
begin_operator
drive t2 c2-l1 c2-ap c2
0
1
0 2 1 0
1
end_operator
begin_operator
drive t2 c2-l1 c2-l2 c2
0
1
0 2 1 2
1
end_operator
begin_operator
drive t2 c2-l2 c2-ap c2
0
1
0 2 2 0
1
end_operator
begin_operator
drive t2 c2-l2 c2-l1 c2
0
1
0 2 2 1
1
end_operator
begin_operator
drive t3 c3-ap c3-l1 c3
0
1
0 1 0 1
1
end_operator
begin_operator
drive t3 c3-ap c3-l2 c3
0
1
0 1 0 2
1
end_operator
begin_operator
drive t3 c3-l1 c3-ap c3
0
1
0 1 1 0
1
end_operator
begin_operator
drive t3 c3-l1 c3-l2 c3
0
1
0 1 1 2
1
end_operator
begin_operator
drive t3 c3-l2 c3-ap c3
0
1
0 1 2 0
1
end_operator
begin_operator
drive t3 c3-l2 c3-l1 c3
0
1
0 1 2 1
1
end_operator
begin_operator
drive t4 c4-ap c4-l1 c4
0
1
0 0 0 1
1
end_operator
begin_operator
drive t4 c4-ap c4-l2 c4
0
1
0 0 0 2
1
end_operator
begin_operator
drive t4 c4-l1 c4-ap c4
0
1
0 0 1 0
1
end_operator
begin_operator
drive t4 c4-l1 c4-l2 c4
0
1
0 0 1 2
1
end_operator
begin_operator
drive t4 c4-l2 c4-ap c4
0
1
0 0 2 0
1
end_operator
begin_operator
drive t4 c4-l2 c4-l1 c4
0
1
0 0 2 1
1
end_operator
begin_operator
fly a1 c1-ap c2-ap
0
1
0 5 0 1
1
end_operator
begin_operator
fly a1 c1-ap c3-ap
0
1
0 5 0 2
1
end_operator
begin_operator
fly a1 c1-ap c4-ap
0
1
0 5 0 3
1
end_operator
begin_operator
fly a1 c2-ap c1-ap
0
1
0 5 1 0
1
end_operator
begin_operator
fly a1 c2-ap c3-ap
0
1
0 5 1 2
1
end_operator
begin_operator
fly a1 c2-ap c4-ap
0
1
0 5 1 3
1
end_operator
begin_operator
fly a1 c3-ap c1-ap
0
1
0 5 2 0
1
end_operator
begin_operator
fly a1 c3-ap c2-ap
0
1
0 5 2 1
1
end_operator
begin_operator
fly a1 c3-ap c4-ap
0
1
0 5 2 3
1
end_operator
begin_operator
fly a1 c4-ap c1-ap
0
1
0 5 3 0
1
end_operator
begin_operator
fly a1 c4-ap c2-ap
0
1
0 5 3 1
1
end_operator
begin_operator
fly a1 c4-ap c3-ap
0
1
0 5 3 2
1
end_operator
begin_operator
fly a2 c1-ap c2-ap
0
1
0 4 0 1
1
end_operator
begin_operator
fly a2 c1-ap c3-ap
0
1
0 4 0 2
1
end_operator
begin_operator
fly a2 c1-ap c4-ap
0
1
0 4 0 3
1
end_operator
begin_operator
fly a2 c2-ap c1-ap
0
1
0 4 1 0
1
end_operator
begin_operator
fly a2 c2-ap c3-ap
0
1
0 4 1 2
1
end_operator
begin_operator
fly a2 c2-ap c4-ap
0
1
0 4 1 3
1
end_operator
begin_operator
fly a2 c3-ap c1-ap
0
1
0 4 2 0
1
end_operator
begin_operator
fly a2 c3-ap c2-ap
0
1
0 4 2 1
1
end_operator
begin_operator
fly a2 c3-ap c4-ap
0
1
0 4 2 3
1
end_operator
begin_operator
fly a2 c4-ap c1-ap
0
1
0 4 3 0
1
end_operator
begin_operator
fly a2 c4-ap c2-ap
0
1
0 4 3 1
1
end_operator
begin_operator
fly a2 c4-ap c3-ap
0
1
0 4 3 2
1
end_operator
begin_operator
load p1 a1 c1-ap
1
5 0
1
0 17 0 12
1
end_operator
begin_operator
load p1 a1 c2-ap
1
5 1
1
0 17 3 12
1
end_operator
begin_operator
load p1 a1 c3-ap
1
5 2
1
0 17 6 12
1
end_operator
begin_operator
load p1 a1 c4-ap
1
5 3
1
0 17 9 12
1
end_operator
begin_operator
load p1 a2 c1-ap
1
4 0
1
0 17 0 13
1
end_operator
begin_operator
load p1 a2 c2-ap
1
4 1
1
0 17 3 13
1
end_operator
begin_operator
load p1 a2 c3-ap
1
4 2
1
0 17 6 13
1
end_operator
begin_operator
load p1 a2 c4-ap
1
4 3
1
0 17 9 13
1
end_operator
begin_operator
load p1 t1 c1-ap
1
3 0
1
0 17 0 14
1
end_operator
begin_operator
load p1 t1 c1-l1
1
3 1
1
0 17 1 14
1
end_operator
begin_operator
load p1 t1 c1-l2
1
3 2
1
0 17 2 14
1
end_operator
begin_operator
load p1 t2 c2-ap
1
2 0
1
0 17 3 15
1
end_operator
begin_operator
load p1 t2 c2-l1
1
2 1
1
0 17 4 15
1
end_operator
begin_operator
load p1 t2 c2-l2
1
2 2
1
0 17 5 15
1
end_operator
begin_operator
load p1 t3 c3-ap
1
1 0
1
0 17 6 16
1
end_operator
begin_operator
load p1 t3 c3-l1
1
1 1
1
0 17 7 16
1
end_operator
begin_operator
load p1 t3 c3-l2
1
1 2
1
0 17 8 16
1
end_operator
begin_operator
load p1 t4 c4-ap
1
0 0
1
0 17 9 17
1
end_operator
begin_operator
load p1 t4 c4-l1
1
0 1
1
0 17 10 17
1
end_operator
begin_operator
load p1 t4 c4-l2
1
0 2
1
0 17 11 17
1
end_operator
begin_operator
load p10 a1 c1-ap
1
5 0
1
0 16 0 12
1
end_operator
begin_operator
load p10 a1 c2-ap
1
5 1
1
0 16 3 12
1
end_operator
begin_operator
load p10 a1 c3-ap
1
5 2
1
0 16 6 12
1
end_operator
begin_operator
load p10 a1 c4-ap
1
5 3
1
0 16 9 12
1
end_operator
begin_operator
load p10 a2 c1-ap
1
4 0
1
0 16 0 13
1
end_operator
begin_operator
load p10 a2 c2-ap
1
4 1
1
0 16 3 13
1
end_operator
begin_operator
load p10 a2 c3-ap
1
4 2
1
0 16 6 13
1
end_operator
begin_operator
load p10 a2 c4-ap
1
4 3
1
0 16 9 13
1
end_operator
begin_operator
load p10 t1 c1-ap
1
3 0
1
0 16 0 14
1
end_operator
begin_operator
load p10 t1 c1-l1
1
3 1
1
0 16 1 14
1
end_operator
begin_operator
load p10 t1 c1-l2
1
3 2
1
0 16 2 14
1
end_operator
begin_operator
load p10 t2 c2-ap
1
2 0
1
0 16 3 15
1
end_operator
begin_operator
load p10 t2 c2-l1
1
2 1
1
0 16 4 15
1
end_operator
begin_operator
load p10 t2 c2-l2
1
2 2
1
0 16 5 15
1
end_operator
begin_operator
load p10 t3 c3-ap
1
1 0
1
0 16 6 16
1
end_operator
begin_operator
load p10 t3 c3-l1
1
1 1
1
0 16 7 16
1
end_operator
begin_operator
load p10 t3 c3-l2
1
1 2
1
0 16 8 16
1
end_operator
begin_operator
load p10 t4 c4-ap
1
0 0
1
0 16 9 17
1
end_operator
begin_operator
load p10 t4 c4-l1
1
0 1
1
0 16 10 17
1
end_operator
begin_operator
load p10 t4 c4-l2
1
0 2
1
0 16 11 17
1
end_operator
begin_operator
load p11 a1 c1-ap
1
5 0
1
0 15 0 12
1
end_operator
begin_operator
load p11 a1 c2-ap
1
5 1
1
0 15 3 12
1
end_operator
begin_operator
load p11 a1 c3-ap
1
5 2
1
0 15 6 12
1
end_operator
begin_operator
load p11 a1 c4-ap
1
5 3
1
0 15 9 12
1
end_operator
begin_operator
load p11 a2 c1-ap
1
4 0
1
0 15 0 13
1
end_operator
begin_operator
load p11 a2 c2-ap
1
4 1
1
0 15 3 13
1
end_operator
begin_operator
load p11 a2 c3-ap
1
4 2
1
0 15 6 13
1
end_operator
begin_operator
load p11 a2 c4-ap
1
4 3
1
0 15 9 13
1
end_operator
begin_operator
load p11 t1 c1-ap
1
3 0
1
0 15 0 14
1
end_operator
begin_operator
load p11 t1 c1-l1
1
3 1
1
0 15 1 14
1
end_operator
begin_operator
load p11 t1 c1-l2
1
3 2
1
0 15 2 14
1
end_operator
begin_operator
load p11 t2 c2-ap
1
2 0
1
0 15 3 15
1
end_operator
begin_operator
load p11 t2 c2-l1
1
2 1
1
0 15 4 15
1
end_operator
begin_operator
load p11 t2 c2-l2
1
2 2
1
0 15 5 15
1
end_operator
begin_operator
load p11 t3 c3-ap
1
1 0
1
0 15 6 16
1
end_operator
begin_operator
load p11 t3 c3-l1
1
1 1
1
0 15 7 16
1
end_operator
begin_operator
load p11 t3 c3-l2
1
1 2
1
0 15 8 16
1
end_operator
begin_operator
load p11 t4 c4-ap
1
0 0
1
0 15 9 17
1
end_operator
begin_operator
load p11 t4 c4-l1
1
0 1
1
0 15 10 17
1
end_operator
begin_operator
load p11 t4 c4-l2
1
0 2
1
0 15 11 17
1
end_operator
begin_operator
load p12 a1 c1-ap
1
5 0
1
0 14 0 12
1
end_operator
begin_operator
load p12 a1 c2-ap
1
5 1
1
0 14 3 12
1
end_operator
begin_operator
load p12 a1 c3-ap
1
5 2
1
0 14 6 12
1
end_operator
begin_operator
load p12 a1 c4-ap
1
5 3
1
0 14 9 12
1
end_operator
begin_operator
load p12 a2 c1-ap
1
4 0
1
0 14 0 13
1
end_operator
begin_operator
load p12 a2 c2-ap
1
4 1
1
0 14 3 13
1
end_operator
begin_operator
load p12 a2 c3-ap
1
4 2
1
0 14 6 13
1
end_operator
begin_operator
load p12 a2 c4-ap
1
4 3
1
0 14 9 13
1
end_operator
begin_operator
load p12 t1 c1-ap
1
3 0
1
0 14 0 14
1
end_operator
begin_operator
load p12 t1 c1-l1
1
3 1
1
0 14 1 14
1
end_operator
begin_operator
load p12 t1 c1-l2
1
3 2
1
0 14 2 14
1
end_operator
begin_operator
load p12 t2 c2-ap
1
2 0
1
0 14 3 15
1
end_operator
begin_operator
load p12 t2 c2-l1
1
2 1
1
0 14 4 15
1
end_operator
begin_operator
load p12 t2 c2-l2
1
2 2
1
0 14 5 15
1
end_operator
begin_operator
load p12 t3 c3-ap
1
1 0
1
0 14 6 16
1
end_operator
begin_operator
load p12 t3 c3-l1
1
1 1
1
0 14 7 16
1
end_operator
begin_operator
load p12 t3 c3-l2
1
1 2
1
0 14 8 16
1
end_operator
begin_operator
load p12 t4 c4-ap
1
0 0
1
0 14 9 17
1
end_operator
begin_operator
load p12 t4 c4-l1
1
0 1
1
0 14 10 17
1
end_operator
begin_operator
load p12 t4 c4-l2
1
0 2
1
0 14 11 17
1
end_operator
begin_operator
load p2 a1 c1-ap
1
5 0
1
0 13 0 12
1
end_operator
begin_operator
load p2 a1 c2-ap
1
5 1
1
0 13 3 12
1
end_operator
begin_operator
load p2 a1 c3-ap
1
5 2
1
0 13 6 12
1
end_operator
begin_operator
load p2 a1 c4-ap
1
5 3
1
0 13 9 12
1
end_operator
begin_operator
load p2 a2 c1-ap
1
4 0
1
0 13 0 13
1
end_operator
begin_operator
load p2 a2 c2-ap
1
4 1
1
0 13 3 13
1
end_operator
begin_operator
load p2 a2 c3-ap
1
4 2
1
0 13 6 13
1
end_operator
begin_operator
load p2 a2 c4-ap
1
4 3
1
0 13 9 13
1
end_operator
begin_operator
load p2 t1 c1-ap
1
3 0
1
0 13 0 14
1
end_operator
begin_operator
load p2 t1 c1-l1
1
3 1
1
0 13 1 14
1
end_operator
begin_operator
load p2 t1 c1-l2
1
3 2
1
0 13 2 14
1
end_operator
begin_operator
load p2 t2 c2-ap
1
2 0
1
0 13 3 15
1
end_operator
begin_operator
load p2 t2 c2-l1
1
2 1
1
0 13 4 15
1
end_operator
begin_operator
load p2 t2 c2-l2
1
2 2
1
0 13 5 15
1
end_operator
begin_operator
load p2 t3 c3-ap
1
1 0
1
0 13 6 16
1
end_operator
begin_operator
load p2 t3 c3-l1
1
1 1
1
0 13 7 16
1
end_operator
begin_operator
load p2 t3 c3-l2
1
1 2
1
0 13 8 16
1
end_operator
begin_operator
load p2 t4 c4-ap
1
0 0
1
0 13 9 17
1
end_operator
begin_operator
load p2 t4 c4-l1
1
0 1
1
0 13 10 17
1
end_operator
begin_operator
load p2 t4 c4-l2
1
0 2
1
0 13 11 17
1
end_operator
begin_operator
load p3 a1 c1-ap
1
5 0
1
0 12 0 12
1
end_operator
begin_operator
load p3 a1 c2-ap
1
5 1
1
0 12 3 12
1
end_operator
begin_operator
load p3 a1 c3-ap
1
5 2
1
0 12 6 12
1
end_operator
begin_operator
load p3 a1 c4-ap
1
5 3
1
0 12 9 12
1
end_operator
begin_operator
load p3 a2 c1-ap
1
4 0
1
0 12 0 13
1
end_operator
begin_operator
load p3 a2 c2-ap
1
4 1
1
0 12 3 13
1
end_operator
begin_operator
load p3 a2 c3-ap
1
4 2
1
0 12 6 13
1
end_operator
begin_operator
load p3 a2 c4-ap
1
4 3
1
0 12 9 13
1
end_operator
begin_operator
load p3 t1 c1-ap
1
3 0
1
0 12 0 14
1
end_operator
begin_operator
load p3 t1 c1-l1
1
3 1
1
0 12 1 14
1
end_operator
begin_operator
load p3 t1 c1-l2
1
3 2
1
0 12 2 14
1
end_operator
begin_operator
load p3 t2 c2-ap
1
2 0
1
0 12 3 15
1
end_operator
begin_operator
load p3 t2 c2-l1
1
2 1
1
0 12 4 15
1
end_operator
begin_operator
load p3 t2 c2-l2
1
2 2
1
0 12 5 15
1
end_operator
begin_operator
load p3 t3 c3-ap
1
1 0
1
0 12 6 16
1
end_operator
begin_operator
load p3 t3 c3-l1
1
1 1
1
0 12 7 16
1
end_operator
begin_operator
load p3 t3 c3-l2
1
1 2
1
0 12 8 16
1
end_operator
begin_operator
load p3 t4 c4-ap
1
0 0
1
0 12 9 17
1
end_operator
begin_operator
load p3 t4 c4-l1
1
0 1
1
0 12 10 17
1
end_operator
begin_operator
load p3 t4 c4-l2
1
0 2
1
0 12 11 17
1
end_operator
begin_operator
load p4 a1 c1-ap
1
5 0
1
0 11 0 12
1
end_operator
begin_operator
load p4 a1 c2-ap
1
5 1
1
0 11 3 12
1
end_operator
begin_operator
load p4 a1 c3-ap
1
5 2
1
0 11 6 12
1
end_operator
begin_operator
load p4 a1 c4-ap
1
5 3
1
0 11 9 12
1
end_operator
begin_operator
load p4 a2 c1-ap
1
4 0
1
0 11 0 13
1
end_operator
begin_operator
load p4 a2 c2-ap
1
4 1
1
0 11 3 13
1
end_operator
begin_operator
load p4 a2 c3-ap
1
4 2
1
0 11 6 13
1
end_operator
begin_operator
load p4 a2 c4-ap
1
4 3
1
0 11 9 13
1
end_operator
begin_operator
load p4 t1 c1-ap
1
3 0
1
0 11 0 14
1
end_operator
begin_operator
load p4 t1 c1-l1
1
3 1
1
0 11 1 14
1
end_operator
begin_operator
load p4 t1 c1-l2
1
3 2
1
0 11 2 14
1
end_operator
begin_operator
load p4 t2 c2-ap
1
2 0
1
0 11 3 15
1
end_operator
begin_operator
load p4 t2 c2-l1
1
2 1
1
0 11 4 15
1
end_operator
begin_operator
load p4 t2 c2-l2
1
2 2
1
0 11 5 15
1
end_operator
begin_operator
load p4 t3 c3-ap
1
1 0
1
0 11 6 16
1
end_operator
begin_operator
load p4 t3 c3-l1
1
1 1
1
0 11 7 16
1
end_operator
begin_operator
load p4 t3 c3-l2
1
1 2
1
0 11 8 16
1
end_operator
begin_operator
load p4 t4 c4-ap
1
0 0
1
0 11 9 17
1
end_operator
begin_operator
load p4 t4 c4-l1
1
0 1
1
0 11 10 17
1
end_operator
begin_operator
load p4 t4 c4-l2
1
0 2
1
0 11 11 17
1
end_operator
begin_operator
load p5 a1 c1-ap
1
5 0
1
0 10 0 12
1
end_operator
begin_operator
load p5 a1 c2-ap
1
5 1
1
0 10 3 12
1
end_operator
begin_operator
load p5 a1 c3-ap
1
5 2
1
0 10 6 12
1
end_operator
begin_operator
load p5 a1 c4-ap
1
5 3
1
0 10 9 12
1
end_operator
begin_operator
load p5 a2 c1-ap
1
4 0
1
0 10 0 13
1
end_operator
begin_operator
load p5 a2 c2-ap
1
4 1
1
0 10 3 13
1
end_operator
begin_operator
load p5 a2 c3-ap
1
4 2
1
0 10 6 13
1
end_operator
begin_operator
load p5 a2 c4-ap
1
4 3
1
0 10 9 13
1
end_operator
begin_operator
load p5 t1 c1-ap
1
3 0
1
0 10 0 14
1
end_operator
begin_operator
load p5 t1 c1-l1
1
3 1
1
0 10 1 14
1
end_operator
begin_operator
load p5 t1 c1-l2
1
3 2
1
0 10 2 14
1
end_operator
begin_operator
load p5 t2 c2-ap
1
2 0
1
0 10 3 15
1
end_operator
begin_operator
load p5 t2 c2-l1
1
2 1
1
0 10 4 15
1
end_operator
begin_operator
load p5 t2 c2-l2
1
2 2
1
0 10 5 15
1
end_operator
begin_operator
load p5 t3 c3-ap
1
1 0
1
0 10 6 16
1
end_operator
begin_operator
load p5 t3 c3-l1
1
1 1
1
0 10 7 16
1
end_operator
begin_operator
load p5 t3 c3-l2
1
1 2
1
0 10 8 16
1
end_operator
begin_operator
load p5 t4 c4-ap
1
0 0
1
0 10 9 17
1
end_operator
begin_operator
load p5 t4 c4-l1
1
0 1
1
0 10 10 17
1
end_operator
begin_operator
load p5 t4 c4-l2
1
0 2
1
0 10 11 17
1
end_operator
begin_operator
load p6 a1 c1-ap
1
5 0
1
0 9 0 12
1
end_operator
begin_operator
load p6 a1 c2-ap
1
5 1
1
0 9 3 12
1
end_operator
begin_operator
load p6 a1 c3-ap
1
5 2
1
0 9 6 12
1
end_operator
begin_operator
load p6 a1 c4-ap
1
5 3
1
0 9 9 12
1
end_operator
begin_operator
load p6 a2 c1-ap
1
4 0
1
0 9 0 13
1
end_operator
begin_operator
load p6 a2 c2-ap
1
4 1
1
0 9 3 13
1
end_operator
begin_operator
load p6 a2 c3-ap
1
4 2
1
0 9 6 13
1
end_operator
begin_operator
load p6 a2 c4-ap
1
4 3
1
0 9 9 13
1
end_operator
begin_operator
load p6 t1 c1-ap
1
3 0
1
0 9 0 14
1
end_operator
begin_operator
load p6 t1 c1-l1
1
3 1
1
0 9 1 14
1
end_operator
begin_operator
load p6 t1 c1-l2
1
3 2
1
0 9 2 14
1
end_operator
begin_operator
load p6 t2 c2-ap
1
2 0
1
0 9 3 15
1
end_operator
begin_operator
load p6 t2 c2-l1
1
2 1
1
0 9 4 15
1
end_operator
begin_operator
load p6 t2 c2-l2
1
2 2
1
0 9 5 15
1
end_operator
begin_operator
load p6 t3 c3-ap
1
1 0
1
0 9 6 16
1
end_operator
begin_operator
load p6 t3 c3-l1
1
1 1
1
0 9 7 16
1
end_operator
begin_operator
load p6 t3 c3-l2
1
1 2
1
0 9 8 16
1
end_operator
begin_operator
load p6 t4 c4-ap
1
0 0
1
0 9 9 17
1
end_operator
begin_operator
load p6 t4 c4-l1
1
0 1
1
0 9 10 17
1
end_operator
begin_operator
load p6 t4 c4-l2
1
0 2
1
0 9 11 17
1
end_operator
begin_operator
load p7 a1 c1-ap
1
5 0
1
0 8 0 12
1
end_operator
begin_operator
load p7 a1 c2-ap
1
5 1
1
0 8 3 12
1
end_operator
begin_operator
load p7 a1 c3-ap
1
5 2
1
0 8 6 12
1
end_operator
begin_operator
load p7 a1 c4-ap
1
5 3
1
0 8 9 12
1
end_operator
begin_operator
load p7 a2 c1-ap
1
4 0
1
0 8 0 13
1
end_operator
begin_operator
load p7 a2 c2-ap
1
4 1
1
0 8 3 13
1
end_operator
begin_operator
load p7 a2 c3-ap
1
4 2
1
0 8 6 13
1
end_operator
begin_operator
load p7 a2 c4-ap
1
4 3
1
0 8 9 13
1
end_operator
begin_operator
load p7 t1 c1-ap
1
3 0
1
0 8 0 14
1
end_operator
begin_operator
load p7 t1 c1-l1
1
3 1
1
0 8 1 14
1
end_operator
begin_operator
load p7 t1 c1-l2
1
3 2
1
0 8 2 14
1
end_operator
begin_operator
load p7 t2 c2-ap
1
2 0
1
0 8 3 15
1
end_operator
begin_operator
load p7 t2 c2-l1
1
2 1
1
0 8 4 15
1
end_operator
begin_operator
load p7 t2 c2-l2
1
2 2
1
0 8 5 15
1
end_operator
begin_operator
load p7 t3 c3-ap
1
1 0
1
0 8 6 16
1
end_operator
begin_operator
load p7 t3 c3-l1
1
1 1
1
0 8 7 16
1
end_operator
begin_operator
load p7 t3 c3-l2
1
1 2
1
0 8 8 16
1
end_operator
begin_operator
load p7 t4 c4-ap
1
0 0
1
0 8 9 17
1
end_operator
begin_operator
load p7 t4 c4-l1
1
0 1
1
0 8 10 17
1
end_operator
begin_operator
load p7 t4 c4-l2
1
0 2
1
0 8 11 17
1
end_operator
begin_operator
load p8 a1 c1-ap
1
5 0
1
0 7 0 12
1
end_operator
begin_operator
load p8 a1 c2-ap
1
5 1
1
0 7 3 12
1
end_operator
begin_operator
load p8 a1 c3-ap
1
5 2
1
0 7 6 12
1
end_operator
begin_operator
load p8 a1 c4-ap
1
5 3
1
0 7 9 12
1
end_operator
begin_operator
load p8 a2 c1-ap
1
4 0
1
0 7 0 13
1
end_operator
begin_operator
load p8 a2 c2-ap
1
4 1
1
0 7 3 13
1
end_operator
begin_operator
load p8 a2 c3-ap
1
4 2
1
0 7 6 13
1
end_operator
begin_operator
load p8 a2 c4-ap
1
4 3
1
0 7 9 13
1
end_operator
begin_operator
load p8 t1 c1-ap
1
3 0
1
0 7 0 14
1
end_operator
begin_operator
load p8 t1 c1-l1
1
3 1
1
0 7 1 14
1
end_operator
begin_operator
load p8 t1 c1-l2
1
3 2
1
0 7 2 14
1
end_operator
begin_operator
load p8 t2 c2-ap
1
2 0
1
0 7 3 15
1
end_operator
begin_operator
load p8 t2 c2-l1
1
2 1
1
0 7 4 15
1
end_operator
begin_operator
load p8 t2 c2-l2
1
2 2
1
0 7 5 15
1
end_operator
begin_operator
load p8 t3 c3-ap
1
1 0
1
0 7 6 16
1
end_operator
begin_operator
load p8 t3 c3-l1
1
1 1
1
0 7 7 16
1
end_operator
begin_operator
load p8 t3 c3-l2
1
1 2
1
0 7 8 16
1
end_operator
begin_operator
load p8 t4 c4-ap
1
0 0
1
0 7 9 17
1
end_operator
begin_operator
load p8 t4 c4-l1
1
0 1
1
0 7 10 17
1
end_operator
begin_operator
load p8 t4 c4-l2
1
0 2
1
0 7 11 17
1
end_operator
begin_operator
load p9 a1 c1-ap
1
5 0
1
0 6 0 12
1
end_operator
begin_operator
load p9 a1 c2-ap
1
5 1
1
0 6 3 12
1
end_operator
begin_operator
load p9 a1 c3-ap
1
5 2
1
0 6 6 12
1
end_operator
begin_operator
load p9 a1 c4-ap
1
5 3
1
0 6 9 12
1
end_operator
begin_operator
load p9 a2 c1-ap
1
4 0
1
0 6 0 13
1
end_operator
begin_operator
load p9 a2 c2-ap
1
4 1
1
0 6 3 13
1
end_operator
begin_operator
load p9 a2 c3-ap
1
4 2
1
0 6 6 13
1
end_operator
begin_operator
load p9 a2 c4-ap
1
4 3
1
0 6 9 13
1
end_operator
begin_operator
load p9 t1 c1-ap
1
3 0
1
0 6 0 14
1
end_operator
begin_operator
load p9 t1 c1-l1
1
3 1
1
0 6 1 14
1
end_operator
begin_operator
load p9 t1 c1-l2
1
3 2
1
0 6 2 14
1
end_operator
begin_operator
load p9 t2 c2-ap
1
2 0
1
0 6 3 15
1
end_operator
begin_operator
load p9 t2 c2-l1
1
2 1
1
0 6 4 15
1
end_operator
begin_operator
load p9 t2 c2-l2
1
2 2
1
0 6 5 15
1
end_operator
begin_operator
load p9 t3 c3-ap
1
1 0
1
0 6 6 16
1
end_operator
begin_operator
load p9 t3 c3-l1
1
1 1
1
0 6 7 16
1
end_operator
begin_operator
load p9 t3 c3-l2
1
1 2
1
0 6 8 16
1
end_operator
begin_operator
load p9 t4 c4-ap
1
0 0
1
0 6 9 17
1
end_operator
begin_operator
load p9 t4 c4-l1
1
0 1
1
0 6 10 17
1
end_operator
begin_operator
load p9 t4 c4-l2
1
0 2
1
0 6 11 17
1
end_operator
begin_operator
unload p1 a1 c1-ap
1
5 0
1
0 17 12 0
1
end_operator
begin_operator
unload p1 a1 c2-ap
1
5 1
1
0 17 12 3
1
end_operator
begin_operator
unload p1 a1 c3-ap
1
5 2
1
0 17 12 6
1
end_operator
begin_operator
unload p1 a1 c4-ap
1
5 3
1
0 17 12 9
1
end_operator
begin_operator
unload p1 a2 c1-ap
1
4 0
1
0 17 13 0
1
end_operator
begin_operator
unload p1 a2 c2-ap
1
4 1
1
0 17 13 3
1
end_operator
begin_operator
unload p1 a2 c3-ap
1
4 2
1
0 17 13 6
1
end_operator
begin_operator
unload p1 a2 c4-ap
1
4 3
1
0 17 13 9
1
end_operator
begin_operator
unload p1 t1 c1-ap
1
3 0
1
0 17 14 0
1
end_operator
begin_operator
unload p1 t1 c1-l1
1
3 1
1
0 17 14 1
1
end_operator
begin_operator
unload p1 t1 c1-l2
1
3 2
1
0 17 14 2
1
end_operator
begin_operator
unload p1 t2 c2-ap
1
2 0
1
0 17 15 3
1
end_operator
begin_operator
unload p1 t2 c2-l1
1
2 1
1
0 17 15 4
1
end_operator
begin_operator
unload p1 t2 c2-l2
1
2 2
1
0 17 15 5
1
end_operator
begin_operator
unload p1 t3 c3-ap
1
1 0
1
0 17 16 6
1
end_operator
begin_operator
unload p1 t3 c3-l1
1
1 1
1
0 17 16 7
1
end_operator
begin_operator
unload p1 t3 c3-l2
1
1 2
1
0 17 16 8
1
end_operator
begin_operator
unload p1 t4 c4-ap
1
0 0
1
0 17 17 9
1
end_operator
begin_operator
unload p1 t4 c4-l1
1
0 1
1
0 17 17 10
1
end_operator
begin_operator
unload p1 t4 c4-l2
1
0 2
1
0 17 17 11
1
end_operator
begin_operator
unload p10 a1 c1-ap
1
5 0
1
0 16 12 0
1
end_operator
begin_operator
unload p10 a1 c2-ap
1
5 1
1
0 16 12 3
1
end_operator
begin_operator
unload p10 a1 c3-ap
1
5 2
1
0 16 12 6
1
end_operator
begin_operator
unload p10 a1 c4-ap
1
5 3
1
0 16 12 9
1
end_operator
begin_operator
unload p10 a2 c1-ap
1
4 0
1
0 16 13 0
1
end_operator
begin_operator
unload p10 a2 c2-ap
1
4 1
1
0 16 13 3
1
end_operator
begin_operator
unload p10 a2 c3-ap
1
4 2
1
0 16 13 6
1
end_operator
begin_operator
unload p10 a2 c4-ap
1
4 3
1
0 16 13 9
1
end_operator
begin_operator
unload p10 t1 c1-ap
1
3 0
1
0 16 14 0
1
end_operator
begin_operator
unload p10 t1 c1-l1
1
3 1
1
0 16 14 1
1
end_operator
begin_operator
unload p10 t1 c1-l2
1
3 2
1
0 16 14 2
1
end_operator
begin_operator
unload p10 t2 c2-ap
1
2 0
1
0 16 15 3
1
end_operator
begin_operator
unload p10 t2 c2-l1
1
2 1
1
0 16 15 4
1
end_operator
begin_operator
unload p10 t2 c2-l2
1
2 2
1
0 16 15 5
1
end_operator
begin_operator
unload p10 t3 c3-ap
1
1 0
1
0 16 16 6
1
end_operator
begin_operator
unload p10 t3 c3-l1
1
1 1
1
0 16 16 7
1
end_operator
begin_operator
unload p10 t3 c3-l2
1
1 2
1
0 16 16 8
1
end_operator
begin_operator
unload p10 t4 c4-ap
1
0 0
1
0 16 17 9
1
end_operator
begin_operator
unload p10 t4 c4-l1
1
0 1
1
0 16 17 10
1
end_operator
begin_operator
unload p10 t4 c4-l2
1
0 2
1
0 16 17 11
1
end_operator
begin_operator
unload p11 a1 c1-ap
1
5 0
1
0 15 12 0
1
end_operator
begin_operator
unload p11 a1 c2-ap
1
5 1
1
0 15 12 3
1
end_operator
begin_operator
unload p11 a1 c3-ap
1
5 2
1
0 15 12 6
1
end_operator
begin_operator
unload p11 a1 c4-ap
1
5 3
1
0 15 12 9
1
end_operator
begin_operator
unload p11 a2 c1-ap
1
4 0
1
0 15 13 0
1
end_operator
begin_operator
unload p11 a2 c2-ap
1
4 1
1
0 15 13 3
1
end_operator
begin_operator
unload p11 a2 c3-ap
1
4 2
1
0 15 13 6
1
end_operator
begin_operator
unload p11 a2 c4-ap
1
4 3
1
0 15 13 9
1
end_operator
begin_operator
unload p11 t1 c1-ap
1
3 0
1
0 15 14 0
1
end_operator
begin_operator
unload p11 t1 c1-l1
1
3 1
1
0 15 14 1
1
end_operator
begin_operator
unload p11 t1 c1-l2
1
3 2
1
0 15 14 2
1
end_operator
begin_operator
unload p11 t2 c2-ap
1
2 0
1
0 15 15 3
1
end_operator
begin_operator
unload p11 t2 c2-l1
1
2 1
1
0 15 15 4
1
end_operator
begin_operator
unload p11 t2 c2-l2
1
2 2
1
0 15 15 5
1
end_operator
begin_operator
unload p11 t3 c3-ap
1
1 0
1
0 15 16 6
1
end_operator
begin_operator
unload p11 t3 c3-l1
1
1 1
1
0 15 16 7
1
end_operator
begin_operator
unload p11 t3 c3-l2
1
1 2
1
0 15 16 8
1
end_operator
begin_operator
unload p11 t4 c4-ap
1
0 0
1
0 15 17 9
1
end_operator
begin_operator
unload p11 t4 c4-l1
1
0 1
1
0 15 17 10
1
end_operator
begin_operator
unload p11 t4 c4-l2
1
0 2
1
0 15 17 11
1
end_operator
begin_operator
unload p12 a1 c1-ap
1
5 0
1
0 14 12 0
1
end_operator
begin_operator
unload p12 a1 c2-ap
1
5 1
1
0 14 12 3
1
end_operator
begin_operator
unload p12 a1 c3-ap
1
5 2
1
0 14 12 6
1
end_operator
begin_operator
unload p12 a1 c4-ap
1
5 3
1
0 14 12 9
1
end_operator
begin_operator
unload p12 a2 c1-ap
1
4 0
1
0 14 13 0
1
end_operator
begin_operator
unload p12 a2 c2-ap
1
4 1
1
0 14 13 3
1
end_operator
begin_operator
unload p12 a2 c3-ap
1
4 2
1
0 14 13 6
1
end_operator
begin_operator
unload p12 a2 c4-ap
1
4 3
1
0 14 13 9
1
end_operator
begin_operator
unload p12 t1 c1-ap
1
3 0
1
0 14 14 0
1
end_operator
begin_operator
unload p12 t1 c1-l1
1
3 1
1
0 14 14 1
1
end_operator
begin_operator
unload p12 t1 c1-l2
1
3 2
1
0 14 14 2
1
end_operator
begin_operator
unload p12 t2 c2-ap
1
2 0
1
0 14 15 3
1
end_operator
begin_operator
unload p12 t2 c2-l1
1
2 1
1
0 14 15 4
1
end_operator
begin_operator
unload p12 t2 c2-l2
1
2 2
1
0 14 15 5
1
end_operator
begin_operator
unload p12 t3 c3-ap
1
1 0
1
0 14 16 6
1
end_operator
begin_operator
unload p12 t3 c3-l1
1
1 1
1
0 14 16 7
1
end_operator
begin_operator
unload p12 t3 c3-l2
1
1 2
1
0 14 16 8
1
end_operator
begin_operator
unload p12 t4 c4-ap
1
0 0
1
0 14 17 9
1
end_operator
begin_operator
unload p12 t4 c4-l1
1
0 1
1
0 14 17 10
1
end_operator
begin_operator
unload p12 t4 c4-l2
1
0 2
1
0 14 17 11
1
end_operator
begin_operator
unload p2 a1 c1-ap
1
5 0
1
0 13 12 0
1
end_operator
begin_operator
unload p2 a1 c2-ap
1
5 1
1
0 13 12 3
1
end_operator
begin_operator
unload p2 a1 c3-ap
1
5 2
1
0 13 12 6
1
end_operator
begin_operator
unload p2 a1 c4-ap
1
5 3
1
0 13 12 9
1
end_operator
begin_operator
unload p2 a2 c1-ap
1
4 0
1
0 13 13 0
1
end_operator
begin_operator
unload p2 a2 c2-ap
1
4 1
1
0 13 13 3
1
end_operator
begin_operator
unload p2 a2 c3-ap
1
4 2
1
0 13 13 6
1
end_operator
begin_operator
unload p2 a2 c4-ap
1
4 3
1
0 13 13 9
1
end_operator
begin_operator
unload p2 t1 c1-ap
1
3 0
1
0 13 14 0
1
end_operator
begin_operator
unload p2 t1 c1-l1
1
3 1
1
0 13 14 1
1
end_operator
begin_operator
unload p2 t1 c1-l2
1
3 2
1
0 13 14 2
1
end_operator
begin_operator
unload p2 t2 c2-ap
1
2 0
1
0 13 15 3
1
end_operator
begin_operator
unload p2 t2 c2-l1
1
2 1
1
0 13 15 4
1
end_operator
begin_operator
unload p2 t2 c2-l2
1
2 2
1
0 13 15 5
1
end_operator
begin_operator
unload p2 t3 c3-ap
1
1 0
1
0 13 16 6
1
end_operator
begin_operator
unload p2 t3 c3-l1
1
1 1
1
0 13 16 7
1
end_operator
begin_operator
unload p2 t3 c3-l2
1
1 2
1
0 13 16 8
1
end_operator
begin_operator
unload p2 t4 c4-ap
1
0 0
1
0 13 17 9
1
end_operator
begin_operator
unload p2 t4 c4-l1
1
0 1
1
0 13 17 10
1
end_operator
begin_operator
unload p2 t4 c4-l2
1
0 2
1
0 13 17 11
1
end_operator
begin_operator
unload p3 a1 c1-ap
1
5 0
1
0 12 12 0
1
end_operator
begin_operator
unload p3 a1 c2-ap
1
5 1
1
0 12 12 3
1
end_operator
begin_operator
unload p3 a1 c3-ap
1
5 2
1
0 12 12 6
1
end_operator
begin_operator
unload p3 a1 c4-ap
1
5 3
1
0 12 12 9
1
end_operator
begin_operator
unload p3 a2 c1-ap
1
4 0
1
0 12 13 0
1
end_operator
begin_operator
unload p3 a2 c2-ap
1
4 1
1
0 12 13 3
1
end_operator
begin_operator
unload p3 a2 c3-ap
1
4 2
1
0 12 13 6
1
end_operator
begin_operator
unload p3 a2 c4-ap
1
4 3
1
0 12 13 9
1
end_operator
begin_operator
unload p3 t1 c1-ap
1
3 0
1
0 12 14 0
1
end_operator
begin_operator
unload p3 t1 c1-l1
1
3 1
1
0 12 14 1
1
end_operator
begin_operator
unload p3 t1 c1-l2
1
3 2
1
0 12 14 2
1
end_operator
begin_operator
unload p3 t2 c2-ap
1
2 0
1
0 12 15 3
1
end_operator
begin_operator
unload p3 t2 c2-l1
1
2 1
1
0 12 15 4
1
end_operator
begin_operator
unload p3 t2 c2-l2
1
2 2
1
0 12 15 5
1
end_operator
begin_operator
unload p3 t3 c3-ap
1
1 0
1
0 12 16 6
1
end_operator
begin_operator
unload p3 t3 c3-l1
1
1 1
1
0 12 16 7
1
end_operator
begin_operator
unload p3 t3 c3-l2
1
1 2
1
0 12 16 8
1
end_operator
begin_operator
unload p3 t4 c4-ap
1
0 0
1
0 12 17 9
1
end_operator
begin_operator
unload p3 t4 c4-l1
1
0 1
1
0 12 17 10
1
end_operator
begin_operator
unload p3 t4 c4-l2
1
0 2
1
0 12 17 11
1
end_operator
begin_operator
unload p4 a1 c1-ap
1
5 0
1
0 11 12 0
1
end_operator
begin_operator
unload p4 a1 c2-ap
1
5 1
1
0 11 12 3
1
end_operator
begin_operator
unload p4 a1 c3-ap
1
5 2
1
0 11 12 6
1
end_operator
begin_operator
unload p4 a1 c4-ap
1
5 3
1
0 11 12 9
1
end_operator
begin_operator
unload p4 a2 c1-ap
1
4 0
1
0 11 13 0
1
end_operator
begin_operator
unload p4 a2 c2-ap
1
4 1
1
0 11 13 3
1
end_operator
begin_operator
unload p4 a2 c3-ap
1
4 2
1
0 11 13 6
1
end_operator
begin_operator
unload p4 a2 c4-ap
1
4 3
1
0 11 13 9
1
end_operator
begin_operator
unload p4 t1 c1-ap
1
3 0
1
0 11 14 0
1
end_operator
begin_operator
unload p4 t1 c1-l1
1
3 1
1
0 11 14 1
1
end_operator
begin_operator
unload p4 t1 c1-l2
1
3 2
1
0 11 14 2
1
end_operator
begin_operator
unload p4 t2 c2-ap
1
2 0
1
0 11 15 3
1
end_operator
begin_operator
unload p4 t2 c2-l1
1
2 1
1
0 11 15 4
1
end_operator
begin_operator
unload p4 t2 c2-l2
1
2 2
1
0 11 15 5
1
end_operator
begin_operator
unload p4 t3 c3-ap
1
1 0
1
0 11 16 6
1
end_operator
begin_operator
unload p4 t3 c3-l1
1
1 1
1
0 11 16 7
1
end_operator
begin_operator
unload p4 t3 c3-l2
1
1 2
1
0 11 16 8
1
end_operator
begin_operator
unload p4 t4 c4-ap
1
0 0
1
0 11 17 9
1
end_operator
begin_operator
unload p4 t4 c4-l1
1
0 1
1
0 11 17 10
1
end_operator
begin_operator
unload p4 t4 c4-l2
1
0 2
1
0 11 17 11
1
end_operator
begin_operator
unload p5 a1 c1-ap
1
5 0
1
0 10 12 0
1
end_operator
begin_operator
unload p5 a1 c2-ap
1
5 1
1
0 10 12 3
1
end_operator
begin_operator
unload p5 a1 c3-ap
1
5 2
1
0 10 12 6
1
end_operator
begin_operator
unload p5 a1 c4-ap
1
5 3
1
0 10 12 9
1
end_operator
begin_operator
unload p5 a2 c1-ap
1
4 0
1
0 10 13 0
1
end_operator
begin_operator
unload p5 a2 c2-ap
1
4 1
1
0 10 13 3
1
end_operator
begin_operator
unload p5 a2 c3-ap
1
4 2
1
0 10 13 6
1
end_operator
begin_operator
unload p5 a2 c4-ap
1
4 3
1
0 10 13 9
1
end_operator
begin_operator
unload p5 t1 c1-ap
1
3 0
1
0 10 14 0
1
end_operator
begin_operator
unload p5 t1 c1-l1
1
3 1
1
0 10 14 1
1
end_operator
begin_operator
unload p5 t1 c1-l2
1
3 2
1
0 10 14 2
1
end_operator
begin_operator
unload p5 t2 c2-ap
1
2 0
1
0 10 15 3
1
end_operator
begin_operator
unload p5 t2 c2-l1
1
2 1
1
0 10 15 4
1
end_operator
begin_operator
unload p5 t2 c2-l2
1
2 2
1
0 10 15 5
1
end_operator
begin_operator
unload p5 t3 c3-ap
1
1 0
1
0 10 16 6
1
end_operator
begin_operator
unload p5 t3 c3-l1
1
1 1
1
0 10 16 7
1
end_operator
begin_operator
unload p5 t3 c3-l2
1
1 2
1
0 10 16 8
1
end_operator
begin_operator
unload p5 t4 c4-ap
1
0 0
1
0 10 17 9
1
end_operator
begin_operator
unload p5 t4 c4-l1
1
0 1
1
0 10 17 10
1
end_operator
begin_operator
unload p5 t4 c4-l2
1
0 2
1
0 10 17 11
1
end_operator
begin_operator
unload p6 a1 c1-ap
1
5 0
1
0 9 12 0
1
end_operator
begin_operator
unload p6 a1 c2-ap
1
5 1
1
0 9 12 3
1
end_operator
begin_operator
unload p6 a1 c3-ap
1
5 2
1
0 9 12 6
1
end_operator
begin_operator
unload p6 a1 c4-ap
1
5 3
1
0 9 12 9
1
end_operator
begin_operator
unload p6 a2 c1-ap
1
4 0
1
0 9 13 0
1
end_operator
begin_operator
unload p6 a2 c2-ap
1
4 1
1
0 9 13 3
1
end_operator
begin_operator
unload p6 a2 c3-ap
1
4 2
1
0 9 13 6
1
end_operator
begin_operator
unload p6 a2 c4-ap
1
4 3
1
0 9 13 9
1
end_operator
begin_operator
unload p6 t1 c1-ap
1
3 0
1
0 9 14 0
1
end_operator
begin_operator
unload p6 t1 c1-l1
1
3 1
1
0 9 14 1
1
end_operator
begin_operator
unload p6 t1 c1-l2
1
3 2
1
0 9 14 2
1
end_operator
begin_operator
unload p6 t2 c2-ap
1
2 0
1
0 9 15 3
1
end_operator
begin_operator
unload p6 t2 c2-l1
1
2 1
1
0 9 15 4
1
end_operator
begin_operator
unload p6 t2 c2-l2
1
2 2
1
0 9 15 5
1
end_operator
begin_operator
unload p6 t3 c3-ap
1
1 0
1
0 9 16 6
1
end_operator
begin_operator
unload p6 t3 c3-l1
1
1 1
1
0 9 16 7
1
end_operator
begin_operator
unload p6 t3 c3-l2
1
1 2
1
0 9 16 8
1
end_operator
begin_operator
unload p6 t4 c4-ap
1
0 0
1
0 9 17 9
1
end_operator
begin_operator
unload p6 t4 c4-l1
1
0 1
1
0 9 17 10
1
end_operator
begin_operator
unload p6 t4 c4-l2
1
0 2
1
0 9 17 11
1
end_operator
begin_operator
unload p7 a1 c1-ap
1
5 0
1
0 8 12 0
1
end_operator
begin_operator
unload p7 a1 c2-ap
1
5 1
1
0 8 12 3
1
end_operator
begin_operator
unload p7 a1 c3-ap
1
5 2
1
0 8 12 6
1
end_operator
begin_operator
unload p7 a1 c4-ap
1
5 3
1
0 8 12 9
1
end_operator
begin_operator
unload p7 a2 c1-ap
1
4 0
1
0 8 13 0
1
end_operator
begin_operator
unload p7 a2 c2-ap
1
4 1
1
0 8 13 3
1
end_operator
begin_operator
unload p7 a2 c3-ap
1
4 2
1
0 8 13 6
1
end_operator
begin_operator
unload p7 a2 c4-ap
1
4 3
1
0 8 13 9
1
end_operator
begin_operator
unload p7 t1 c1-ap
1
3 0
1
0 8 14 0
1
end_operator
begin_operator
unload p7 t1 c1-l1
1
3 1
1
0 8 14 1
1
end_operator
begin_operator
unload p7 t1 c1-l2
1
3 2
1
0 8 14 2
1
end_operator
begin_operator
unload p7 t2 c2-ap
1
2 0
1
0 8 15 3
1
end_operator
begin_operator
unload p7 t2 c2-l1
1
2 1
1
0 8 15 4
1
end_operator
begin_operator
unload p7 t2 c2-l2
1
2 2
1
0 8 15 5
1
end_operator
begin_operator
unload p7 t3 c3-ap
1
1 0
1
0 8 16 6
1
end_operator
begin_operator
unload p7 t3 c3-l1
1
1 1
1
0 8 16 7
1
end_operator
begin_operator
unload p7 t3 c3-l2
1
1 2
1
0 8 16 8
1
end_operator
begin_operator
unload p7 t4 c4-ap
1
0 0
1
0 8 17 9
1
end_operator
begin_operator
unload p7 t4 c4-l1
1
0 1
1
0 8 17 10
1
end_operator
begin_operator
unload p7 t4 c4-l2
1
0 2
1
0 8 17 11
1
end_operator
begin_operator
unload p8 a1 c1-ap
1
5 0
1
0 7 12 0
1
end_operator
begin_operator
unload p8 a1 c2-ap
1
5 1
1
0 7 12 3
1
end_operator
begin_operator
unload p8 a1 c3-ap
1
5 2
1
0 7 12 6
1
end_operator
begin_operator
unload p8 a1 c4-ap
1
5 3
1
0 7 12 9
1
end_operator
begin_operator
unload p8 a2 c1-ap
1
4 0
1
0 7 13 0
1
end_operator
begin_operator
unload p8 a2 c2-ap
1
4 1
1
0 7 13 3
1
end_operator
begin_operator
unload p8 a2 c3-ap
1
4 2
1
0 7 13 6
1
end_operator
begin_operator
unload p8 a2 c4-ap
1
4 3
1
0 7 13 9
1
end_operator
begin_operator
unload p8 t1 c1-ap
1
3 0
1
0 7 14 0
1
end_operator
begin_operator
unload p8 t1 c1-l1
1
3 1
1
0 7 14 1
1
end_operator
begin_operator
unload p8 t1 c1-l2
1
3 2
1
0 7 14 2
1
end_operator
begin_operator
unload p8 t2 c2-ap
1
2 0
1
0 7 15 3
1
end_operator
begin_operator
unload p8 t2 c2-l1
1
2 1
1
0 7 15 4
1
end_operator
begin_operator
unload p8 t2 c2-l2
1
2 2
1
0 7 15 5
1
end_operator
begin_operator
unload p8 t3 c3-ap
1
1 0
1
0 7 16 6
1
end_operator
begin_operator
unload p8 t3 c3-l1
1
1 1
1
0 7 16 7
1
end_operator
begin_operator
unload p8 t3 c3-l2
1
1 2
1
0 7 16 8
1
end_operator
begin_operator
unload p8 t4 c4-ap
1
0 0
1
0 7 17 9
1
end_operator
begin_operator
unload p8 t4 c4-l1
1
0 1
1
0 7 17 10
1
end_operator
begin_operator
unload p8 t4 c4-l2
1
0 2
1
0 7 17 11
1
end_operator
begin_operator
unload p9 a1 c1-ap
1
5 0
1
0 6 12 0
1
end_operator
begin_operator
unload p9 a1 c2-ap
1
5 1
1
0 6 12 3
1
end_operator
begin_operator
unload p9 a1 c3-ap
1
5 2
1
0 6 12 6
1
end_operator
begin_operator
unload p9 a1 c4-ap
1
5 3
1
0 6 12 9
1
end_operator
begin_operator
unload p9 a2 c1-ap
1
4 0
1
0 6 13 0
1
end_operator
begin_operator
unload p9 a2 c2-ap
1
4 1
1
0 6 13 3
1
end_operator
begin_operator
unload p9 a2 c3-ap
1
4 2
1
0 6 13 6
1
end_operator
begin_operator
unload p9 a2 c4-ap
1
4 3
1
0 6 13 9
1
end_operator
begin_operator
unload p9 t1 c1-ap
1
3 0
1
0 6 14 0
1
end_operator
begin_operator
unload p9 t1 c1-l1
1
3 1
1
0 6 14 1
1
end_operator
begin_operator
unload p9 t1 c1-l2
1
3 2
1
0 6 14 2
1
end_operator
begin_operator
unload p9 t2 c2-ap
1
2 0
1
0 6 15 3
1
end_operator
begin_operator
unload p9 t2 c2-l1
1
2 1
1
0 6 15 4
1
end_operator
begin_operator
unload p9 t2 c2-l2
1
2 2
1
0 6 15 5
1
end_operator
begin_operator
unload p9 t3 c3-ap
1
1 0
1
0 6 16 6
1
end_operator
begin_operator
unload p9 t3 c3-l1
1
1 1
1
0 6 16 7
1
end_operator
begin_operator
unload p9 t3 c3-l2
1
1 2
1
0 6 16 8
1
end_operator
begin_operator
unload p9 t4 c4-ap
1
0 0
1
0 6 17 9
1
end_operator
begin_operator
unload p9 t4 c4-l1
1
0 1
1
0 6 17 10
1
end_operator
begin_operator
unload p9 t4 c4-l2
1
0 2
1
0 6 17 11
1
end_operator
0
