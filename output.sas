begin_version
3
end_version
begin_metric
0
end_metric
41
begin_variable
var0
-1
15
Atom empty(h0)
Atom in(p0, h0)
Atom in(p1, h0)
Atom in(p10, h0)
Atom in(p11, h0)
Atom in(p12, h0)
Atom in(p13, h0)
Atom in(p2, h0)
Atom in(p3, h0)
Atom in(p4, h0)
Atom in(p5, h0)
Atom in(p6, h0)
Atom in(p7, h0)
Atom in(p8, h0)
Atom in(p9, h0)
end_variable
begin_variable
var1
-1
15
Atom empty(h1)
Atom in(p0, h1)
Atom in(p1, h1)
Atom in(p10, h1)
Atom in(p11, h1)
Atom in(p12, h1)
Atom in(p13, h1)
Atom in(p2, h1)
Atom in(p3, h1)
Atom in(p4, h1)
Atom in(p5, h1)
Atom in(p6, h1)
Atom in(p7, h1)
Atom in(p8, h1)
Atom in(p9, h1)
end_variable
begin_variable
var2
-1
15
Atom empty(h10)
Atom in(p0, h10)
Atom in(p1, h10)
Atom in(p10, h10)
Atom in(p11, h10)
Atom in(p12, h10)
Atom in(p13, h10)
Atom in(p2, h10)
Atom in(p3, h10)
Atom in(p4, h10)
Atom in(p5, h10)
Atom in(p6, h10)
Atom in(p7, h10)
Atom in(p8, h10)
Atom in(p9, h10)
end_variable
begin_variable
var3
-1
15
Atom empty(h11)
Atom in(p0, h11)
Atom in(p1, h11)
Atom in(p10, h11)
Atom in(p11, h11)
Atom in(p12, h11)
Atom in(p13, h11)
Atom in(p2, h11)
Atom in(p3, h11)
Atom in(p4, h11)
Atom in(p5, h11)
Atom in(p6, h11)
Atom in(p7, h11)
Atom in(p8, h11)
Atom in(p9, h11)
end_variable
begin_variable
var4
-1
15
Atom empty(h12)
Atom in(p0, h12)
Atom in(p1, h12)
Atom in(p10, h12)
Atom in(p11, h12)
Atom in(p12, h12)
Atom in(p13, h12)
Atom in(p2, h12)
Atom in(p3, h12)
Atom in(p4, h12)
Atom in(p5, h12)
Atom in(p6, h12)
Atom in(p7, h12)
Atom in(p8, h12)
Atom in(p9, h12)
end_variable
begin_variable
var5
-1
15
Atom empty(h2)
Atom in(p0, h2)
Atom in(p1, h2)
Atom in(p10, h2)
Atom in(p11, h2)
Atom in(p12, h2)
Atom in(p13, h2)
Atom in(p2, h2)
Atom in(p3, h2)
Atom in(p4, h2)
Atom in(p5, h2)
Atom in(p6, h2)
Atom in(p7, h2)
Atom in(p8, h2)
Atom in(p9, h2)
end_variable
begin_variable
var6
-1
15
Atom empty(h3)
Atom in(p0, h3)
Atom in(p1, h3)
Atom in(p10, h3)
Atom in(p11, h3)
Atom in(p12, h3)
Atom in(p13, h3)
Atom in(p2, h3)
Atom in(p3, h3)
Atom in(p4, h3)
Atom in(p5, h3)
Atom in(p6, h3)
Atom in(p7, h3)
Atom in(p8, h3)
Atom in(p9, h3)
end_variable
begin_variable
var7
-1
2
Atom unplaced(p0)
NegatedAtom unplaced(p0)
end_variable
begin_variable
var8
-1
2
Atom unplaced(p1)
NegatedAtom unplaced(p1)
end_variable
begin_variable
var9
-1
2
Atom unplaced(p10)
NegatedAtom unplaced(p10)
end_variable
begin_variable
var10
-1
15
Atom empty(h4)
Atom in(p0, h4)
Atom in(p1, h4)
Atom in(p10, h4)
Atom in(p11, h4)
Atom in(p12, h4)
Atom in(p13, h4)
Atom in(p2, h4)
Atom in(p3, h4)
Atom in(p4, h4)
Atom in(p5, h4)
Atom in(p6, h4)
Atom in(p7, h4)
Atom in(p8, h4)
Atom in(p9, h4)
end_variable
begin_variable
var11
-1
2
Atom unplaced(p11)
NegatedAtom unplaced(p11)
end_variable
begin_variable
var12
-1
2
Atom unplaced(p12)
NegatedAtom unplaced(p12)
end_variable
begin_variable
var13
-1
15
Atom empty(h5)
Atom in(p0, h5)
Atom in(p1, h5)
Atom in(p10, h5)
Atom in(p11, h5)
Atom in(p12, h5)
Atom in(p13, h5)
Atom in(p2, h5)
Atom in(p3, h5)
Atom in(p4, h5)
Atom in(p5, h5)
Atom in(p6, h5)
Atom in(p7, h5)
Atom in(p8, h5)
Atom in(p9, h5)
end_variable
begin_variable
var14
-1
2
Atom unplaced(p13)
NegatedAtom unplaced(p13)
end_variable
begin_variable
var15
-1
2
Atom unplaced(p2)
NegatedAtom unplaced(p2)
end_variable
begin_variable
var16
-1
15
Atom empty(h6)
Atom in(p0, h6)
Atom in(p1, h6)
Atom in(p10, h6)
Atom in(p11, h6)
Atom in(p12, h6)
Atom in(p13, h6)
Atom in(p2, h6)
Atom in(p3, h6)
Atom in(p4, h6)
Atom in(p5, h6)
Atom in(p6, h6)
Atom in(p7, h6)
Atom in(p8, h6)
Atom in(p9, h6)
end_variable
begin_variable
var17
-1
2
Atom unplaced(p3)
NegatedAtom unplaced(p3)
end_variable
begin_variable
var18
-1
2
Atom unplaced(p4)
NegatedAtom unplaced(p4)
end_variable
begin_variable
var19
-1
15
Atom empty(h7)
Atom in(p0, h7)
Atom in(p1, h7)
Atom in(p10, h7)
Atom in(p11, h7)
Atom in(p12, h7)
Atom in(p13, h7)
Atom in(p2, h7)
Atom in(p3, h7)
Atom in(p4, h7)
Atom in(p5, h7)
Atom in(p6, h7)
Atom in(p7, h7)
Atom in(p8, h7)
Atom in(p9, h7)
end_variable
begin_variable
var20
-1
2
Atom unplaced(p5)
NegatedAtom unplaced(p5)
end_variable
begin_variable
var21
-1
2
Atom unplaced(p6)
NegatedAtom unplaced(p6)
end_variable
begin_variable
var22
-1
15
Atom empty(h8)
Atom in(p0, h8)
Atom in(p1, h8)
Atom in(p10, h8)
Atom in(p11, h8)
Atom in(p12, h8)
Atom in(p13, h8)
Atom in(p2, h8)
Atom in(p3, h8)
Atom in(p4, h8)
Atom in(p5, h8)
Atom in(p6, h8)
Atom in(p7, h8)
Atom in(p8, h8)
Atom in(p9, h8)
end_variable
begin_variable
var23
-1
2
Atom unplaced(p7)
NegatedAtom unplaced(p7)
end_variable
begin_variable
var24
-1
2
Atom unplaced(p8)
NegatedAtom unplaced(p8)
end_variable
begin_variable
var25
-1
15
Atom empty(h9)
Atom in(p0, h9)
Atom in(p1, h9)
Atom in(p10, h9)
Atom in(p11, h9)
Atom in(p12, h9)
Atom in(p13, h9)
Atom in(p2, h9)
Atom in(p3, h9)
Atom in(p4, h9)
Atom in(p5, h9)
Atom in(p6, h9)
Atom in(p7, h9)
Atom in(p8, h9)
Atom in(p9, h9)
end_variable
begin_variable
var26
-1
2
Atom unplaced(p9)
NegatedAtom unplaced(p9)
end_variable
begin_variable
var27
-1
2
Atom placed(p9)
NegatedAtom placed(p9)
end_variable
begin_variable
var28
-1
2
Atom placed(p8)
NegatedAtom placed(p8)
end_variable
begin_variable
var29
-1
2
Atom placed(p7)
NegatedAtom placed(p7)
end_variable
begin_variable
var30
-1
2
Atom placed(p6)
NegatedAtom placed(p6)
end_variable
begin_variable
var31
-1
2
Atom placed(p5)
NegatedAtom placed(p5)
end_variable
begin_variable
var32
-1
2
Atom placed(p4)
NegatedAtom placed(p4)
end_variable
begin_variable
var33
-1
2
Atom placed(p3)
NegatedAtom placed(p3)
end_variable
begin_variable
var34
-1
2
Atom placed(p2)
NegatedAtom placed(p2)
end_variable
begin_variable
var35
-1
2
Atom placed(p13)
NegatedAtom placed(p13)
end_variable
begin_variable
var36
-1
2
Atom placed(p12)
NegatedAtom placed(p12)
end_variable
begin_variable
var37
-1
2
Atom placed(p11)
NegatedAtom placed(p11)
end_variable
begin_variable
var38
-1
2
Atom placed(p10)
NegatedAtom placed(p10)
end_variable
begin_variable
var39
-1
2
Atom placed(p1)
NegatedAtom placed(p1)
end_variable
begin_variable
var40
-1
2
Atom placed(p0)
NegatedAtom placed(p0)
end_variable
14
begin_mutex_group
14
0 1
1 1
2 1
3 1
4 1
5 1
6 1
10 1
13 1
16 1
19 1
22 1
25 1
7 0
end_mutex_group
begin_mutex_group
14
0 2
1 2
2 2
3 2
4 2
5 2
6 2
10 2
13 2
16 2
19 2
22 2
25 2
8 0
end_mutex_group
begin_mutex_group
14
0 3
1 3
2 3
3 3
4 3
5 3
6 3
10 3
13 3
16 3
19 3
22 3
25 3
9 0
end_mutex_group
begin_mutex_group
14
0 4
1 4
2 4
3 4
4 4
5 4
6 4
10 4
13 4
16 4
19 4
22 4
25 4
11 0
end_mutex_group
begin_mutex_group
14
0 5
1 5
2 5
3 5
4 5
5 5
6 5
10 5
13 5
16 5
19 5
22 5
25 5
12 0
end_mutex_group
begin_mutex_group
14
0 6
1 6
2 6
3 6
4 6
5 6
6 6
10 6
13 6
16 6
19 6
22 6
25 6
14 0
end_mutex_group
begin_mutex_group
14
0 7
1 7
2 7
3 7
4 7
5 7
6 7
10 7
13 7
16 7
19 7
22 7
25 7
15 0
end_mutex_group
begin_mutex_group
14
0 8
1 8
2 8
3 8
4 8
5 8
6 8
10 8
13 8
16 8
19 8
22 8
25 8
17 0
end_mutex_group
begin_mutex_group
14
0 9
1 9
2 9
3 9
4 9
5 9
6 9
10 9
13 9
16 9
19 9
22 9
25 9
18 0
end_mutex_group
begin_mutex_group
14
0 10
1 10
2 10
3 10
4 10
5 10
6 10
10 10
13 10
16 10
19 10
22 10
25 10
20 0
end_mutex_group
begin_mutex_group
14
0 11
1 11
2 11
3 11
4 11
5 11
6 11
10 11
13 11
16 11
19 11
22 11
25 11
21 0
end_mutex_group
begin_mutex_group
14
0 12
1 12
2 12
3 12
4 12
5 12
6 12
10 12
13 12
16 12
19 12
22 12
25 12
23 0
end_mutex_group
begin_mutex_group
14
0 13
1 13
2 13
3 13
4 13
5 13
6 13
10 13
13 13
16 13
19 13
22 13
25 13
24 0
end_mutex_group
begin_mutex_group
14
0 14
1 14
2 14
3 14
4 14
5 14
6 14
10 14
13 14
16 14
19 14
22 14
25 14
26 0
end_mutex_group
begin_state
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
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
end_state
begin_goal
14
27 0
28 0
29 0
30 0
31 0
32 0
33 0
34 0
35 0
36 0
37 0
38 0
39 0
40 0
end_goal
364
begin_operator
place p0 h0
0
3
0 0 0 1
0 40 -1 0
0 7 0 1
1
end_operator
begin_operator
place p0 h1
0
3
0 1 0 1
0 40 -1 0
0 7 0 1
1
end_operator
begin_operator
place p0 h10
0
3
0 2 0 1
0 40 -1 0
0 7 0 1
1
end_operator
begin_operator
place p0 h11
0
3
0 3 0 1
0 40 -1 0
0 7 0 1
1
end_operator
begin_operator
place p0 h12
0
3
0 4 0 1
0 40 -1 0
0 7 0 1
1
end_operator
begin_operator
place p0 h2
0
3
0 5 0 1
0 40 -1 0
0 7 0 1
1
end_operator
begin_operator
place p0 h3
0
3
0 6 0 1
0 40 -1 0
0 7 0 1
1
end_operator
begin_operator
place p0 h4
0
3
0 10 0 1
0 40 -1 0
0 7 0 1
1
end_operator
begin_operator
place p0 h5
0
3
0 13 0 1
0 40 -1 0
0 7 0 1
1
end_operator
begin_operator
place p0 h6
0
3
0 16 0 1
0 40 -1 0
0 7 0 1
1
end_operator
begin_operator
place p0 h7
0
3
0 19 0 1
0 40 -1 0
0 7 0 1
1
end_operator
begin_operator
place p0 h8
0
3
0 22 0 1
0 40 -1 0
0 7 0 1
1
end_operator
begin_operator
place p0 h9
0
3
0 25 0 1
0 40 -1 0
0 7 0 1
1
end_operator
begin_operator
place p1 h0
0
3
0 0 0 2
0 39 -1 0
0 8 0 1
1
end_operator
begin_operator
place p1 h1
0
3
0 1 0 2
0 39 -1 0
0 8 0 1
1
end_operator
begin_operator
place p1 h10
0
3
0 2 0 2
0 39 -1 0
0 8 0 1
1
end_operator
begin_operator
place p1 h11
0
3
0 3 0 2
0 39 -1 0
0 8 0 1
1
end_operator
begin_operator
place p1 h12
0
3
0 4 0 2
0 39 -1 0
0 8 0 1
1
end_operator
begin_operator
place p1 h2
0
3
0 5 0 2
0 39 -1 0
0 8 0 1
1
end_operator
begin_operator
place p1 h3
0
3
0 6 0 2
0 39 -1 0
0 8 0 1
1
end_operator
begin_operator
place p1 h4
0
3
0 10 0 2
0 39 -1 0
0 8 0 1
1
end_operator
begin_operator
place p1 h5
0
3
0 13 0 2
0 39 -1 0
0 8 0 1
1
end_operator
begin_operator
place p1 h6
0
3
0 16 0 2
0 39 -1 0
0 8 0 1
1
end_operator
begin_operator
place p1 h7
0
3
0 19 0 2
0 39 -1 0
0 8 0 1
1
end_operator
begin_operator
place p1 h8
0
3
0 22 0 2
0 39 -1 0
0 8 0 1
1
end_operator
begin_operator
place p1 h9
0
3
0 25 0 2
0 39 -1 0
0 8 0 1
1
end_operator
begin_operator
place p10 h0
0
3
0 0 0 3
0 38 -1 0
0 9 0 1
1
end_operator
begin_operator
place p10 h1
0
3
0 1 0 3
0 38 -1 0
0 9 0 1
1
end_operator
begin_operator
place p10 h10
0
3
0 2 0 3
0 38 -1 0
0 9 0 1
1
end_operator
begin_operator
place p10 h11
0
3
0 3 0 3
0 38 -1 0
0 9 0 1
1
end_operator
begin_operator
place p10 h12
0
3
0 4 0 3
0 38 -1 0
0 9 0 1
1
end_operator
begin_operator
place p10 h2
0
3
0 5 0 3
0 38 -1 0
0 9 0 1
1
end_operator
begin_operator
place p10 h3
0
3
0 6 0 3
0 38 -1 0
0 9 0 1
1
end_operator
begin_operator
place p10 h4
0
3
0 10 0 3
0 38 -1 0
0 9 0 1
1
end_operator
begin_operator
place p10 h5
0
3
0 13 0 3
0 38 -1 0
0 9 0 1
1
end_operator
begin_operator
place p10 h6
0
3
0 16 0 3
0 38 -1 0
0 9 0 1
1
end_operator
begin_operator
place p10 h7
0
3
0 19 0 3
0 38 -1 0
0 9 0 1
1
end_operator
begin_operator
place p10 h8
0
3
0 22 0 3
0 38 -1 0
0 9 0 1
1
end_operator
begin_operator
place p10 h9
0
3
0 25 0 3
0 38 -1 0
0 9 0 1
1
end_operator
begin_operator
place p11 h0
0
3
0 0 0 4
0 37 -1 0
0 11 0 1
1
end_operator
begin_operator
place p11 h1
0
3
0 1 0 4
0 37 -1 0
0 11 0 1
1
end_operator
begin_operator
place p11 h10
0
3
0 2 0 4
0 37 -1 0
0 11 0 1
1
end_operator
begin_operator
place p11 h11
0
3
0 3 0 4
0 37 -1 0
0 11 0 1
1
end_operator
begin_operator
place p11 h12
0
3
0 4 0 4
0 37 -1 0
0 11 0 1
1
end_operator
begin_operator
place p11 h2
0
3
0 5 0 4
0 37 -1 0
0 11 0 1
1
end_operator
begin_operator
place p11 h3
0
3
0 6 0 4
0 37 -1 0
0 11 0 1
1
end_operator
begin_operator
place p11 h4
0
3
0 10 0 4
0 37 -1 0
0 11 0 1
1
end_operator
begin_operator
place p11 h5
0
3
0 13 0 4
0 37 -1 0
0 11 0 1
1
end_operator
begin_operator
place p11 h6
0
3
0 16 0 4
0 37 -1 0
0 11 0 1
1
end_operator
begin_operator
place p11 h7
0
3
0 19 0 4
0 37 -1 0
0 11 0 1
1
end_operator
begin_operator
place p11 h8
0
3
0 22 0 4
0 37 -1 0
0 11 0 1
1
end_operator
begin_operator
place p11 h9
0
3
0 25 0 4
0 37 -1 0
0 11 0 1
1
end_operator
begin_operator
place p12 h0
0
3
0 0 0 5
0 36 -1 0
0 12 0 1
1
end_operator
begin_operator
place p12 h1
0
3
0 1 0 5
0 36 -1 0
0 12 0 1
1
end_operator
begin_operator
place p12 h10
0
3
0 2 0 5
0 36 -1 0
0 12 0 1
1
end_operator
begin_operator
place p12 h11
0
3
0 3 0 5
0 36 -1 0
0 12 0 1
1
end_operator
begin_operator
place p12 h12
0
3
0 4 0 5
0 36 -1 0
0 12 0 1
1
end_operator
begin_operator
place p12 h2
0
3
0 5 0 5
0 36 -1 0
0 12 0 1
1
end_operator
begin_operator
place p12 h3
0
3
0 6 0 5
0 36 -1 0
0 12 0 1
1
end_operator
begin_operator
place p12 h4
0
3
0 10 0 5
0 36 -1 0
0 12 0 1
1
end_operator
begin_operator
place p12 h5
0
3
0 13 0 5
0 36 -1 0
0 12 0 1
1
end_operator
begin_operator
place p12 h6
0
3
0 16 0 5
0 36 -1 0
0 12 0 1
1
end_operator
begin_operator
place p12 h7
0
3
0 19 0 5
0 36 -1 0
0 12 0 1
1
end_operator
begin_operator
place p12 h8
0
3
0 22 0 5
0 36 -1 0
0 12 0 1
1
end_operator
begin_operator
place p12 h9
0
3
0 25 0 5
0 36 -1 0
0 12 0 1
1
end_operator
begin_operator
place p13 h0
0
3
0 0 0 6
0 35 -1 0
0 14 0 1
1
end_operator
begin_operator
place p13 h1
0
3
0 1 0 6
0 35 -1 0
0 14 0 1
1
end_operator
begin_operator
place p13 h10
0
3
0 2 0 6
0 35 -1 0
0 14 0 1
1
end_operator
begin_operator
place p13 h11
0
3
0 3 0 6
0 35 -1 0
0 14 0 1
1
end_operator
begin_operator
place p13 h12
0
3
0 4 0 6
0 35 -1 0
0 14 0 1
1
end_operator
begin_operator
place p13 h2
0
3
0 5 0 6
0 35 -1 0
0 14 0 1
1
end_operator
begin_operator
place p13 h3
0
3
0 6 0 6
0 35 -1 0
0 14 0 1
1
end_operator
begin_operator
place p13 h4
0
3
0 10 0 6
0 35 -1 0
0 14 0 1
1
end_operator
begin_operator
place p13 h5
0
3
0 13 0 6
0 35 -1 0
0 14 0 1
1
end_operator
begin_operator
place p13 h6
0
3
0 16 0 6
0 35 -1 0
0 14 0 1
1
end_operator
begin_operator
place p13 h7
0
3
0 19 0 6
0 35 -1 0
0 14 0 1
1
end_operator
begin_operator
place p13 h8
0
3
0 22 0 6
0 35 -1 0
0 14 0 1
1
end_operator
begin_operator
place p13 h9
0
3
0 25 0 6
0 35 -1 0
0 14 0 1
1
end_operator
begin_operator
place p2 h0
0
3
0 0 0 7
0 34 -1 0
0 15 0 1
1
end_operator
begin_operator
place p2 h1
0
3
0 1 0 7
0 34 -1 0
0 15 0 1
1
end_operator
begin_operator
place p2 h10
0
3
0 2 0 7
0 34 -1 0
0 15 0 1
1
end_operator
begin_operator
place p2 h11
0
3
0 3 0 7
0 34 -1 0
0 15 0 1
1
end_operator
begin_operator
place p2 h12
0
3
0 4 0 7
0 34 -1 0
0 15 0 1
1
end_operator
begin_operator
place p2 h2
0
3
0 5 0 7
0 34 -1 0
0 15 0 1
1
end_operator
begin_operator
place p2 h3
0
3
0 6 0 7
0 34 -1 0
0 15 0 1
1
end_operator
begin_operator
place p2 h4
0
3
0 10 0 7
0 34 -1 0
0 15 0 1
1
end_operator
begin_operator
place p2 h5
0
3
0 13 0 7
0 34 -1 0
0 15 0 1
1
end_operator
begin_operator
place p2 h6
0
3
0 16 0 7
0 34 -1 0
0 15 0 1
1
end_operator
begin_operator
place p2 h7
0
3
0 19 0 7
0 34 -1 0
0 15 0 1
1
end_operator
begin_operator
place p2 h8
0
3
0 22 0 7
0 34 -1 0
0 15 0 1
1
end_operator
begin_operator
place p2 h9
0
3
0 25 0 7
0 34 -1 0
0 15 0 1
1
end_operator
begin_operator
place p3 h0
0
3
0 0 0 8
0 33 -1 0
0 17 0 1
1
end_operator
begin_operator
place p3 h1
0
3
0 1 0 8
0 33 -1 0
0 17 0 1
1
end_operator
begin_operator
place p3 h10
0
3
0 2 0 8
0 33 -1 0
0 17 0 1
1
end_operator
begin_operator
place p3 h11
0
3
0 3 0 8
0 33 -1 0
0 17 0 1
1
end_operator
begin_operator
place p3 h12
0
3
0 4 0 8
0 33 -1 0
0 17 0 1
1
end_operator
begin_operator
place p3 h2
0
3
0 5 0 8
0 33 -1 0
0 17 0 1
1
end_operator
begin_operator
place p3 h3
0
3
0 6 0 8
0 33 -1 0
0 17 0 1
1
end_operator
begin_operator
place p3 h4
0
3
0 10 0 8
0 33 -1 0
0 17 0 1
1
end_operator
begin_operator
place p3 h5
0
3
0 13 0 8
0 33 -1 0
0 17 0 1
1
end_operator
begin_operator
place p3 h6
0
3
0 16 0 8
0 33 -1 0
0 17 0 1
1
end_operator
begin_operator
place p3 h7
0
3
0 19 0 8
0 33 -1 0
0 17 0 1
1
end_operator
begin_operator
place p3 h8
0
3
0 22 0 8
0 33 -1 0
0 17 0 1
1
end_operator
begin_operator
place p3 h9
0
3
0 25 0 8
0 33 -1 0
0 17 0 1
1
end_operator
begin_operator
place p4 h0
0
3
0 0 0 9
0 32 -1 0
0 18 0 1
1
end_operator
begin_operator
place p4 h1
0
3
0 1 0 9
0 32 -1 0
0 18 0 1
1
end_operator
begin_operator
place p4 h10
0
3
0 2 0 9
0 32 -1 0
0 18 0 1
1
end_operator
begin_operator
place p4 h11
0
3
0 3 0 9
0 32 -1 0
0 18 0 1
1
end_operator
begin_operator
place p4 h12
0
3
0 4 0 9
0 32 -1 0
0 18 0 1
1
end_operator
begin_operator
place p4 h2
0
3
0 5 0 9
0 32 -1 0
0 18 0 1
1
end_operator
begin_operator
place p4 h3
0
3
0 6 0 9
0 32 -1 0
0 18 0 1
1
end_operator
begin_operator
place p4 h4
0
3
0 10 0 9
0 32 -1 0
0 18 0 1
1
end_operator
begin_operator
place p4 h5
0
3
0 13 0 9
0 32 -1 0
0 18 0 1
1
end_operator
begin_operator
place p4 h6
0
3
0 16 0 9
0 32 -1 0
0 18 0 1
1
end_operator
begin_operator
place p4 h7
0
3
0 19 0 9
0 32 -1 0
0 18 0 1
1
end_operator
begin_operator
place p4 h8
0
3
0 22 0 9
0 32 -1 0
0 18 0 1
1
end_operator
begin_operator
place p4 h9
0
3
0 25 0 9
0 32 -1 0
0 18 0 1
1
end_operator
begin_operator
place p5 h0
0
3
0 0 0 10
0 31 -1 0
0 20 0 1
1
end_operator
begin_operator
place p5 h1
0
3
0 1 0 10
0 31 -1 0
0 20 0 1
1
end_operator
begin_operator
place p5 h10
0
3
0 2 0 10
0 31 -1 0
0 20 0 1
1
end_operator
begin_operator
place p5 h11
0
3
0 3 0 10
0 31 -1 0
0 20 0 1
1
end_operator
begin_operator
place p5 h12
0
3
0 4 0 10
0 31 -1 0
0 20 0 1
1
end_operator
begin_operator
place p5 h2
0
3
0 5 0 10
0 31 -1 0
0 20 0 1
1
end_operator
begin_operator
place p5 h3
0
3
0 6 0 10
0 31 -1 0
0 20 0 1
1
end_operator
begin_operator
place p5 h4
0
3
0 10 0 10
0 31 -1 0
0 20 0 1
1
end_operator
begin_operator
place p5 h5
0
3
0 13 0 10
0 31 -1 0
0 20 0 1
1
end_operator
begin_operator
place p5 h6
0
3
0 16 0 10
0 31 -1 0
0 20 0 1
1
end_operator
begin_operator
place p5 h7
0
3
0 19 0 10
0 31 -1 0
0 20 0 1
1
end_operator
begin_operator
place p5 h8
0
3
0 22 0 10
0 31 -1 0
0 20 0 1
1
end_operator
begin_operator
place p5 h9
0
3
0 25 0 10
0 31 -1 0
0 20 0 1
1
end_operator
begin_operator
place p6 h0
0
3
0 0 0 11
0 30 -1 0
0 21 0 1
1
end_operator
begin_operator
place p6 h1
0
3
0 1 0 11
0 30 -1 0
0 21 0 1
1
end_operator
begin_operator
place p6 h10
0
3
0 2 0 11
0 30 -1 0
0 21 0 1
1
end_operator
begin_operator
place p6 h11
0
3
0 3 0 11
0 30 -1 0
0 21 0 1
1
end_operator
begin_operator
place p6 h12
0
3
0 4 0 11
0 30 -1 0
0 21 0 1
1
end_operator
begin_operator
place p6 h2
0
3
0 5 0 11
0 30 -1 0
0 21 0 1
1
end_operator
begin_operator
place p6 h3
0
3
0 6 0 11
0 30 -1 0
0 21 0 1
1
end_operator
begin_operator
place p6 h4
0
3
0 10 0 11
0 30 -1 0
0 21 0 1
1
end_operator
begin_operator
place p6 h5
0
3
0 13 0 11
0 30 -1 0
0 21 0 1
1
end_operator
begin_operator
place p6 h6
0
3
0 16 0 11
0 30 -1 0
0 21 0 1
1
end_operator
begin_operator
place p6 h7
0
3
0 19 0 11
0 30 -1 0
0 21 0 1
1
end_operator
begin_operator
place p6 h8
0
3
0 22 0 11
0 30 -1 0
0 21 0 1
1
end_operator
begin_operator
place p6 h9
0
3
0 25 0 11
0 30 -1 0
0 21 0 1
1
end_operator
begin_operator
place p7 h0
0
3
0 0 0 12
0 29 -1 0
0 23 0 1
1
end_operator
begin_operator
place p7 h1
0
3
0 1 0 12
0 29 -1 0
0 23 0 1
1
end_operator
begin_operator
place p7 h10
0
3
0 2 0 12
0 29 -1 0
0 23 0 1
1
end_operator
begin_operator
place p7 h11
0
3
0 3 0 12
0 29 -1 0
0 23 0 1
1
end_operator
begin_operator
place p7 h12
0
3
0 4 0 12
0 29 -1 0
0 23 0 1
1
end_operator
begin_operator
place p7 h2
0
3
0 5 0 12
0 29 -1 0
0 23 0 1
1
end_operator
begin_operator
place p7 h3
0
3
0 6 0 12
0 29 -1 0
0 23 0 1
1
end_operator
begin_operator
place p7 h4
0
3
0 10 0 12
0 29 -1 0
0 23 0 1
1
end_operator
begin_operator
place p7 h5
0
3
0 13 0 12
0 29 -1 0
0 23 0 1
1
end_operator
begin_operator
place p7 h6
0
3
0 16 0 12
0 29 -1 0
0 23 0 1
1
end_operator
begin_operator
place p7 h7
0
3
0 19 0 12
0 29 -1 0
0 23 0 1
1
end_operator
begin_operator
place p7 h8
0
3
0 22 0 12
0 29 -1 0
0 23 0 1
1
end_operator
begin_operator
place p7 h9
0
3
0 25 0 12
0 29 -1 0
0 23 0 1
1
end_operator
begin_operator
place p8 h0
0
3
0 0 0 13
0 28 -1 0
0 24 0 1
1
end_operator
begin_operator
place p8 h1
0
3
0 1 0 13
0 28 -1 0
0 24 0 1
1
end_operator
begin_operator
place p8 h10
0
3
0 2 0 13
0 28 -1 0
0 24 0 1
1
end_operator
begin_operator
place p8 h11
0
3
0 3 0 13
0 28 -1 0
0 24 0 1
1
end_operator
begin_operator
place p8 h12
0
3
0 4 0 13
0 28 -1 0
0 24 0 1
1
end_operator
begin_operator
place p8 h2
0
3
0 5 0 13
0 28 -1 0
0 24 0 1
1
end_operator
begin_operator
place p8 h3
0
3
0 6 0 13
0 28 -1 0
0 24 0 1
1
end_operator
begin_operator
place p8 h4
0
3
0 10 0 13
0 28 -1 0
0 24 0 1
1
end_operator
begin_operator
place p8 h5
0
3
0 13 0 13
0 28 -1 0
0 24 0 1
1
end_operator
begin_operator
place p8 h6
0
3
0 16 0 13
0 28 -1 0
0 24 0 1
1
end_operator
begin_operator
place p8 h7
0
3
0 19 0 13
0 28 -1 0
0 24 0 1
1
end_operator
begin_operator
place p8 h8
0
3
0 22 0 13
0 28 -1 0
0 24 0 1
1
end_operator
begin_operator
place p8 h9
0
3
0 25 0 13
0 28 -1 0
0 24 0 1
1
end_operator
begin_operator
place p9 h0
0
3
0 0 0 14
0 27 -1 0
0 26 0 1
1
end_operator
begin_operator
place p9 h1
0
3
0 1 0 14
0 27 -1 0
0 26 0 1
1
end_operator
begin_operator
place p9 h10
0
3
0 2 0 14
0 27 -1 0
0 26 0 1
1
end_operator
begin_operator
place p9 h11
0
3
0 3 0 14
0 27 -1 0
0 26 0 1
1
end_operator
begin_operator
place p9 h12
0
3
0 4 0 14
0 27 -1 0
0 26 0 1
1
end_operator
begin_operator
place p9 h2
0
3
0 5 0 14
0 27 -1 0
0 26 0 1
1
end_operator
begin_operator
place p9 h3
0
3
0 6 0 14
0 27 -1 0
0 26 0 1
1
end_operator
begin_operator
place p9 h4
0
3
0 10 0 14
0 27 -1 0
0 26 0 1
1
end_operator
begin_operator
place p9 h5
0
3
0 13 0 14
0 27 -1 0
0 26 0 1
1
end_operator
begin_operator
place p9 h6
0
3
0 16 0 14
0 27 -1 0
0 26 0 1
1
end_operator
begin_operator
place p9 h7
0
3
0 19 0 14
0 27 -1 0
0 26 0 1
1
end_operator
begin_operator
place p9 h8
0
3
0 22 0 14
0 27 -1 0
0 26 0 1
1
end_operator
begin_operator
place p9 h9
0
3
0 25 0 14
0 27 -1 0
0 26 0 1
1
end_operator
begin_operator
take p0 h0
0
3
0 0 1 0
0 40 -1 1
0 7 -1 0
1
end_operator
begin_operator
take p0 h1
0
3
0 1 1 0
0 40 -1 1
0 7 -1 0
1
end_operator
begin_operator
take p0 h10
0
3
0 2 1 0
0 40 -1 1
0 7 -1 0
1
end_operator
begin_operator
take p0 h11
0
3
0 3 1 0
0 40 -1 1
0 7 -1 0
1
end_operator
begin_operator
take p0 h12
0
3
0 4 1 0
0 40 -1 1
0 7 -1 0
1
end_operator
begin_operator
take p0 h2
0
3
0 5 1 0
0 40 -1 1
0 7 -1 0
1
end_operator
begin_operator
take p0 h3
0
3
0 6 1 0
0 40 -1 1
0 7 -1 0
1
end_operator
begin_operator
take p0 h4
0
3
0 10 1 0
0 40 -1 1
0 7 -1 0
1
end_operator
begin_operator
take p0 h5
0
3
0 13 1 0
0 40 -1 1
0 7 -1 0
1
end_operator
begin_operator
take p0 h6
0
3
0 16 1 0
0 40 -1 1
0 7 -1 0
1
end_operator
begin_operator
take p0 h7
0
3
0 19 1 0
0 40 -1 1
0 7 -1 0
1
end_operator
begin_operator
take p0 h8
0
3
0 22 1 0
0 40 -1 1
0 7 -1 0
1
end_operator
begin_operator
take p0 h9
0
3
0 25 1 0
0 40 -1 1
0 7 -1 0
1
end_operator
begin_operator
take p1 h0
0
3
0 0 2 0
0 39 -1 1
0 8 -1 0
1
end_operator
begin_operator
take p1 h1
0
3
0 1 2 0
0 39 -1 1
0 8 -1 0
1
end_operator
begin_operator
take p1 h10
0
3
0 2 2 0
0 39 -1 1
0 8 -1 0
1
end_operator
begin_operator
take p1 h11
0
3
0 3 2 0
0 39 -1 1
0 8 -1 0
1
end_operator
begin_operator
take p1 h12
0
3
0 4 2 0
0 39 -1 1
0 8 -1 0
1
end_operator
begin_operator
take p1 h2
0
3
0 5 2 0
0 39 -1 1
0 8 -1 0
1
end_operator
begin_operator
take p1 h3
0
3
0 6 2 0
0 39 -1 1
0 8 -1 0
1
end_operator
begin_operator
take p1 h4
0
3
0 10 2 0
0 39 -1 1
0 8 -1 0
1
end_operator
begin_operator
take p1 h5
0
3
0 13 2 0
0 39 -1 1
0 8 -1 0
1
end_operator
begin_operator
take p1 h6
0
3
0 16 2 0
0 39 -1 1
0 8 -1 0
1
end_operator
begin_operator
take p1 h7
0
3
0 19 2 0
0 39 -1 1
0 8 -1 0
1
end_operator
begin_operator
take p1 h8
0
3
0 22 2 0
0 39 -1 1
0 8 -1 0
1
end_operator
begin_operator
take p1 h9
0
3
0 25 2 0
0 39 -1 1
0 8 -1 0
1
end_operator
begin_operator
take p10 h0
0
3
0 0 3 0
0 38 -1 1
0 9 -1 0
1
end_operator
begin_operator
take p10 h1
0
3
0 1 3 0
0 38 -1 1
0 9 -1 0
1
end_operator
begin_operator
take p10 h10
0
3
0 2 3 0
0 38 -1 1
0 9 -1 0
1
end_operator
begin_operator
take p10 h11
0
3
0 3 3 0
0 38 -1 1
0 9 -1 0
1
end_operator
begin_operator
take p10 h12
0
3
0 4 3 0
0 38 -1 1
0 9 -1 0
1
end_operator
begin_operator
take p10 h2
0
3
0 5 3 0
0 38 -1 1
0 9 -1 0
1
end_operator
begin_operator
take p10 h3
0
3
0 6 3 0
0 38 -1 1
0 9 -1 0
1
end_operator
begin_operator
take p10 h4
0
3
0 10 3 0
0 38 -1 1
0 9 -1 0
1
end_operator
begin_operator
take p10 h5
0
3
0 13 3 0
0 38 -1 1
0 9 -1 0
1
end_operator
begin_operator
take p10 h6
0
3
0 16 3 0
0 38 -1 1
0 9 -1 0
1
end_operator
begin_operator
take p10 h7
0
3
0 19 3 0
0 38 -1 1
0 9 -1 0
1
end_operator
begin_operator
take p10 h8
0
3
0 22 3 0
0 38 -1 1
0 9 -1 0
1
end_operator
begin_operator
take p10 h9
0
3
0 25 3 0
0 38 -1 1
0 9 -1 0
1
end_operator
begin_operator
take p11 h0
0
3
0 0 4 0
0 37 -1 1
0 11 -1 0
1
end_operator
begin_operator
take p11 h1
0
3
0 1 4 0
0 37 -1 1
0 11 -1 0
1
end_operator
begin_operator
take p11 h10
0
3
0 2 4 0
0 37 -1 1
0 11 -1 0
1
end_operator
begin_operator
take p11 h11
0
3
0 3 4 0
0 37 -1 1
0 11 -1 0
1
end_operator
begin_operator
take p11 h12
0
3
0 4 4 0
0 37 -1 1
0 11 -1 0
1
end_operator
begin_operator
take p11 h2
0
3
0 5 4 0
0 37 -1 1
0 11 -1 0
1
end_operator
begin_operator
take p11 h3
0
3
0 6 4 0
0 37 -1 1
0 11 -1 0
1
end_operator
begin_operator
take p11 h4
0
3
0 10 4 0
0 37 -1 1
0 11 -1 0
1
end_operator
begin_operator
take p11 h5
0
3
0 13 4 0
0 37 -1 1
0 11 -1 0
1
end_operator
begin_operator
take p11 h6
0
3
0 16 4 0
0 37 -1 1
0 11 -1 0
1
end_operator
begin_operator
take p11 h7
0
3
0 19 4 0
0 37 -1 1
0 11 -1 0
1
end_operator
begin_operator
take p11 h8
0
3
0 22 4 0
0 37 -1 1
0 11 -1 0
1
end_operator
begin_operator
take p11 h9
0
3
0 25 4 0
0 37 -1 1
0 11 -1 0
1
end_operator
begin_operator
take p12 h0
0
3
0 0 5 0
0 36 -1 1
0 12 -1 0
1
end_operator
begin_operator
take p12 h1
0
3
0 1 5 0
0 36 -1 1
0 12 -1 0
1
end_operator
begin_operator
take p12 h10
0
3
0 2 5 0
0 36 -1 1
0 12 -1 0
1
end_operator
begin_operator
take p12 h11
0
3
0 3 5 0
0 36 -1 1
0 12 -1 0
1
end_operator
begin_operator
take p12 h12
0
3
0 4 5 0
0 36 -1 1
0 12 -1 0
1
end_operator
begin_operator
take p12 h2
0
3
0 5 5 0
0 36 -1 1
0 12 -1 0
1
end_operator
begin_operator
take p12 h3
0
3
0 6 5 0
0 36 -1 1
0 12 -1 0
1
end_operator
begin_operator
take p12 h4
0
3
0 10 5 0
0 36 -1 1
0 12 -1 0
1
end_operator
begin_operator
take p12 h5
0
3
0 13 5 0
0 36 -1 1
0 12 -1 0
1
end_operator
begin_operator
take p12 h6
0
3
0 16 5 0
0 36 -1 1
0 12 -1 0
1
end_operator
begin_operator
take p12 h7
0
3
0 19 5 0
0 36 -1 1
0 12 -1 0
1
end_operator
begin_operator
take p12 h8
0
3
0 22 5 0
0 36 -1 1
0 12 -1 0
1
end_operator
begin_operator
take p12 h9
0
3
0 25 5 0
0 36 -1 1
0 12 -1 0
1
end_operator
begin_operator
take p13 h0
0
3
0 0 6 0
0 35 -1 1
0 14 -1 0
1
end_operator
begin_operator
take p13 h1
0
3
0 1 6 0
0 35 -1 1
0 14 -1 0
1
end_operator
begin_operator
take p13 h10
0
3
0 2 6 0
0 35 -1 1
0 14 -1 0
1
end_operator
begin_operator
take p13 h11
0
3
0 3 6 0
0 35 -1 1
0 14 -1 0
1
end_operator
begin_operator
take p13 h12
0
3
0 4 6 0
0 35 -1 1
0 14 -1 0
1
end_operator
begin_operator
take p13 h2
0
3
0 5 6 0
0 35 -1 1
0 14 -1 0
1
end_operator
begin_operator
take p13 h3
0
3
0 6 6 0
0 35 -1 1
0 14 -1 0
1
end_operator
begin_operator
take p13 h4
0
3
0 10 6 0
0 35 -1 1
0 14 -1 0
1
end_operator
begin_operator
take p13 h5
0
3
0 13 6 0
0 35 -1 1
0 14 -1 0
1
end_operator
begin_operator
take p13 h6
0
3
0 16 6 0
0 35 -1 1
0 14 -1 0
1
end_operator
begin_operator
take p13 h7
0
3
0 19 6 0
0 35 -1 1
0 14 -1 0
1
end_operator
begin_operator
take p13 h8
0
3
0 22 6 0
0 35 -1 1
0 14 -1 0
1
end_operator
begin_operator
take p13 h9
0
3
0 25 6 0
0 35 -1 1
0 14 -1 0
1
end_operator
begin_operator
take p2 h0
0
3
0 0 7 0
0 34 -1 1
0 15 -1 0
1
end_operator
begin_operator
take p2 h1
0
3
0 1 7 0
0 34 -1 1
0 15 -1 0
1
end_operator
begin_operator
take p2 h10
0
3
0 2 7 0
0 34 -1 1
0 15 -1 0
1
end_operator
begin_operator
take p2 h11
0
3
0 3 7 0
0 34 -1 1
0 15 -1 0
1
end_operator
begin_operator
take p2 h12
0
3
0 4 7 0
0 34 -1 1
0 15 -1 0
1
end_operator
begin_operator
take p2 h2
0
3
0 5 7 0
0 34 -1 1
0 15 -1 0
1
end_operator
begin_operator
take p2 h3
0
3
0 6 7 0
0 34 -1 1
0 15 -1 0
1
end_operator
begin_operator
take p2 h4
0
3
0 10 7 0
0 34 -1 1
0 15 -1 0
1
end_operator
begin_operator
take p2 h5
0
3
0 13 7 0
0 34 -1 1
0 15 -1 0
1
end_operator
begin_operator
take p2 h6
0
3
0 16 7 0
0 34 -1 1
0 15 -1 0
1
end_operator
begin_operator
take p2 h7
0
3
0 19 7 0
0 34 -1 1
0 15 -1 0
1
end_operator
begin_operator
take p2 h8
0
3
0 22 7 0
0 34 -1 1
0 15 -1 0
1
end_operator
begin_operator
take p2 h9
0
3
0 25 7 0
0 34 -1 1
0 15 -1 0
1
end_operator
begin_operator
take p3 h0
0
3
0 0 8 0
0 33 -1 1
0 17 -1 0
1
end_operator
begin_operator
take p3 h1
0
3
0 1 8 0
0 33 -1 1
0 17 -1 0
1
end_operator
begin_operator
take p3 h10
0
3
0 2 8 0
0 33 -1 1
0 17 -1 0
1
end_operator
begin_operator
take p3 h11
0
3
0 3 8 0
0 33 -1 1
0 17 -1 0
1
end_operator
begin_operator
take p3 h12
0
3
0 4 8 0
0 33 -1 1
0 17 -1 0
1
end_operator
begin_operator
take p3 h2
0
3
0 5 8 0
0 33 -1 1
0 17 -1 0
1
end_operator
begin_operator
take p3 h3
0
3
0 6 8 0
0 33 -1 1
0 17 -1 0
1
end_operator
begin_operator
take p3 h4
0
3
0 10 8 0
0 33 -1 1
0 17 -1 0
1
end_operator
begin_operator
take p3 h5
0
3
0 13 8 0
0 33 -1 1
0 17 -1 0
1
end_operator
begin_operator
take p3 h6
0
3
0 16 8 0
0 33 -1 1
0 17 -1 0
1
end_operator
begin_operator
take p3 h7
0
3
0 19 8 0
0 33 -1 1
0 17 -1 0
1
end_operator
begin_operator
take p3 h8
0
3
0 22 8 0
0 33 -1 1
0 17 -1 0
1
end_operator
begin_operator
take p3 h9
0
3
0 25 8 0
0 33 -1 1
0 17 -1 0
1
end_operator
begin_operator
take p4 h0
0
3
0 0 9 0
0 32 -1 1
0 18 -1 0
1
end_operator
begin_operator
take p4 h1
0
3
0 1 9 0
0 32 -1 1
0 18 -1 0
1
end_operator
begin_operator
take p4 h10
0
3
0 2 9 0
0 32 -1 1
0 18 -1 0
1
end_operator
begin_operator
take p4 h11
0
3
0 3 9 0
0 32 -1 1
0 18 -1 0
1
end_operator
begin_operator
take p4 h12
0
3
0 4 9 0
0 32 -1 1
0 18 -1 0
1
end_operator
begin_operator
take p4 h2
0
3
0 5 9 0
0 32 -1 1
0 18 -1 0
1
end_operator
begin_operator
take p4 h3
0
3
0 6 9 0
0 32 -1 1
0 18 -1 0
1
end_operator
begin_operator
take p4 h4
0
3
0 10 9 0
0 32 -1 1
0 18 -1 0
1
end_operator
begin_operator
take p4 h5
0
3
0 13 9 0
0 32 -1 1
0 18 -1 0
1
end_operator
begin_operator
take p4 h6
0
3
0 16 9 0
0 32 -1 1
0 18 -1 0
1
end_operator
begin_operator
take p4 h7
0
3
0 19 9 0
0 32 -1 1
0 18 -1 0
1
end_operator
begin_operator
take p4 h8
0
3
0 22 9 0
0 32 -1 1
0 18 -1 0
1
end_operator
begin_operator
take p4 h9
0
3
0 25 9 0
0 32 -1 1
0 18 -1 0
1
end_operator
begin_operator
take p5 h0
0
3
0 0 10 0
0 31 -1 1
0 20 -1 0
1
end_operator
begin_operator
take p5 h1
0
3
0 1 10 0
0 31 -1 1
0 20 -1 0
1
end_operator
begin_operator
take p5 h10
0
3
0 2 10 0
0 31 -1 1
0 20 -1 0
1
end_operator
begin_operator
take p5 h11
0
3
0 3 10 0
0 31 -1 1
0 20 -1 0
1
end_operator
begin_operator
take p5 h12
0
3
0 4 10 0
0 31 -1 1
0 20 -1 0
1
end_operator
begin_operator
take p5 h2
0
3
0 5 10 0
0 31 -1 1
0 20 -1 0
1
end_operator
begin_operator
take p5 h3
0
3
0 6 10 0
0 31 -1 1
0 20 -1 0
1
end_operator
begin_operator
take p5 h4
0
3
0 10 10 0
0 31 -1 1
0 20 -1 0
1
end_operator
begin_operator
take p5 h5
0
3
0 13 10 0
0 31 -1 1
0 20 -1 0
1
end_operator
begin_operator
take p5 h6
0
3
0 16 10 0
0 31 -1 1
0 20 -1 0
1
end_operator
begin_operator
take p5 h7
0
3
0 19 10 0
0 31 -1 1
0 20 -1 0
1
end_operator
begin_operator
take p5 h8
0
3
0 22 10 0
0 31 -1 1
0 20 -1 0
1
end_operator
begin_operator
take p5 h9
0
3
0 25 10 0
0 31 -1 1
0 20 -1 0
1
end_operator
begin_operator
take p6 h0
0
3
0 0 11 0
0 30 -1 1
0 21 -1 0
1
end_operator
begin_operator
take p6 h1
0
3
0 1 11 0
0 30 -1 1
0 21 -1 0
1
end_operator
begin_operator
take p6 h10
0
3
0 2 11 0
0 30 -1 1
0 21 -1 0
1
end_operator
begin_operator
take p6 h11
0
3
0 3 11 0
0 30 -1 1
0 21 -1 0
1
end_operator
begin_operator
take p6 h12
0
3
0 4 11 0
0 30 -1 1
0 21 -1 0
1
end_operator
begin_operator
take p6 h2
0
3
0 5 11 0
0 30 -1 1
0 21 -1 0
1
end_operator
begin_operator
take p6 h3
0
3
0 6 11 0
0 30 -1 1
0 21 -1 0
1
end_operator
begin_operator
take p6 h4
0
3
0 10 11 0
0 30 -1 1
0 21 -1 0
1
end_operator
begin_operator
take p6 h5
0
3
0 13 11 0
0 30 -1 1
0 21 -1 0
1
end_operator
begin_operator
take p6 h6
0
3
0 16 11 0
0 30 -1 1
0 21 -1 0
1
end_operator
begin_operator
take p6 h7
0
3
0 19 11 0
0 30 -1 1
0 21 -1 0
1
end_operator
begin_operator
take p6 h8
0
3
0 22 11 0
0 30 -1 1
0 21 -1 0
1
end_operator
begin_operator
take p6 h9
0
3
0 25 11 0
0 30 -1 1
0 21 -1 0
1
end_operator
begin_operator
take p7 h0
0
3
0 0 12 0
0 29 -1 1
0 23 -1 0
1
end_operator
begin_operator
take p7 h1
0
3
0 1 12 0
0 29 -1 1
0 23 -1 0
1
end_operator
begin_operator
take p7 h10
0
3
0 2 12 0
0 29 -1 1
0 23 -1 0
1
end_operator
begin_operator
take p7 h11
0
3
0 3 12 0
0 29 -1 1
0 23 -1 0
1
end_operator
begin_operator
take p7 h12
0
3
0 4 12 0
0 29 -1 1
0 23 -1 0
1
end_operator
begin_operator
take p7 h2
0
3
0 5 12 0
0 29 -1 1
0 23 -1 0
1
end_operator
begin_operator
take p7 h3
0
3
0 6 12 0
0 29 -1 1
0 23 -1 0
1
end_operator
begin_operator
take p7 h4
0
3
0 10 12 0
0 29 -1 1
0 23 -1 0
1
end_operator
begin_operator
take p7 h5
0
3
0 13 12 0
0 29 -1 1
0 23 -1 0
1
end_operator
begin_operator
take p7 h6
0
3
0 16 12 0
0 29 -1 1
0 23 -1 0
1
end_operator
begin_operator
take p7 h7
0
3
0 19 12 0
0 29 -1 1
0 23 -1 0
1
end_operator
begin_operator
take p7 h8
0
3
0 22 12 0
0 29 -1 1
0 23 -1 0
1
end_operator
begin_operator
take p7 h9
0
3
0 25 12 0
0 29 -1 1
0 23 -1 0
1
end_operator
begin_operator
take p8 h0
0
3
0 0 13 0
0 28 -1 1
0 24 -1 0
1
end_operator
begin_operator
take p8 h1
0
3
0 1 13 0
0 28 -1 1
0 24 -1 0
1
end_operator
begin_operator
take p8 h10
0
3
0 2 13 0
0 28 -1 1
0 24 -1 0
1
end_operator
begin_operator
take p8 h11
0
3
0 3 13 0
0 28 -1 1
0 24 -1 0
1
end_operator
begin_operator
take p8 h12
0
3
0 4 13 0
0 28 -1 1
0 24 -1 0
1
end_operator
begin_operator
take p8 h2
0
3
0 5 13 0
0 28 -1 1
0 24 -1 0
1
end_operator
begin_operator
take p8 h3
0
3
0 6 13 0
0 28 -1 1
0 24 -1 0
1
end_operator
begin_operator
take p8 h4
0
3
0 10 13 0
0 28 -1 1
0 24 -1 0
1
end_operator
begin_operator
take p8 h5
0
3
0 13 13 0
0 28 -1 1
0 24 -1 0
1
end_operator
begin_operator
take p8 h6
0
3
0 16 13 0
0 28 -1 1
0 24 -1 0
1
end_operator
begin_operator
take p8 h7
0
3
0 19 13 0
0 28 -1 1
0 24 -1 0
1
end_operator
begin_operator
take p8 h8
0
3
0 22 13 0
0 28 -1 1
0 24 -1 0
1
end_operator
begin_operator
take p8 h9
0
3
0 25 13 0
0 28 -1 1
0 24 -1 0
1
end_operator
begin_operator
take p9 h0
0
3
0 0 14 0
0 27 -1 1
0 26 -1 0
1
end_operator
begin_operator
take p9 h1
0
3
0 1 14 0
0 27 -1 1
0 26 -1 0
1
end_operator
begin_operator
take p9 h10
0
3
0 2 14 0
0 27 -1 1
0 26 -1 0
1
end_operator
begin_operator
take p9 h11
0
3
0 3 14 0
0 27 -1 1
0 26 -1 0
1
end_operator
begin_operator
take p9 h12
0
3
0 4 14 0
0 27 -1 1
0 26 -1 0
1
end_operator
begin_operator
take p9 h2
0
3
0 5 14 0
0 27 -1 1
0 26 -1 0
1
end_operator
begin_operator
take p9 h3
0
3
0 6 14 0
0 27 -1 1
0 26 -1 0
1
end_operator
begin_operator
take p9 h4
0
3
0 10 14 0
0 27 -1 1
0 26 -1 0
1
end_operator
begin_operator
take p9 h5
0
3
0 13 14 0
0 27 -1 1
0 26 -1 0
1
end_operator
begin_operator
take p9 h6
0
3
0 16 14 0
0 27 -1 1
0 26 -1 0
1
end_operator
begin_operator
take p9 h7
0
3
0 19 14 0
0 27 -1 1
0 26 -1 0
1
end_operator
begin_operator
take p9 h8
0
3
0 22 14 0
0 27 -1 1
0 26 -1 0
1
end_operator
begin_operator
take p9 h9
0
3
0 25 14 0
0 27 -1 1
0 26 -1 0
1
end_operator
0
