;; "Drag" kernels for all-Bernstein lattices, WebAssembly SIMD (128-bit, f32x4, 4 points per
;; iteration): one control point (i,j,k) moved by Δ = (ex,ey,ez) adds w·Δ to every point, and its
;; rank-one update Δ ⊗ ∇w to every point's Jacobian.
;;
;; Only MVP + fixed-width SIMD instructions (no relaxed-simd, no FMA): runs on Node 20 (V8 11.3)
;; and current browsers without flags. Built by scripts/build-wasm.mjs into
;; src/core/wasm/dragKernelsBinary.ts; the JS wrapper is src/core/wasm/DragKernels.ts, whose header
;; documents the layouts. In short (all f32, byte pointers, sb = stride in bytes):
;;
;;   wx, wy, wz, dx, dy, dz   one table row each (the row of node i, j or k: already offset)
;;   pos, nrm                 xyz interleaved: pos[3p + comp]
;;   J                        9 rows sb apart: a0 a1 a2 b0 b1 b2 c0 c1 c2 (columns a, b, c)
;;   rn                       rest normals, 3 rows sb apart
;;   det                      one row
;;   mp                       (dragWithPointDuals) the duals: per group of 4 points, 9 vectors
;;                            [entry r of M for the 4 points], r = 0..8, 144 bytes a group
;;
;; `nb` is the number of points processed times 4 (bytes of one row): > 0, a multiple of 16
;; (4 points). All loops are do-while loops that stop on pointer equality.
;;
;; Per point:  w = wx·wy·wz                         pos += w·Δ
;;             gs = dx·(wy·wz)  gt = (wx·dy)·wz  gu = (wx·wy)·dz
;;             h = Mᵀ(gs,gt,gu)   (M row-major: h0 = gs·M0 + gt·M3 + gu·M6, …; one M for all
;;                                 points in dragWithNormals, each point's own in dragWithPointDuals)
;;             a += Δ·h0, b += Δ·h1, c += Δ·h2      (J columns)
;;   and with write = 1:  detJ = a·(b×c),  n' = n0·(b×c) + n1·(c×a) + n2·(a×b),
;;                        normal = n'/|n'|  (0 where |n'| is 0)
;;
;; Interleaved xyz of 4 points = 3 vectors [x0 y0 z0 x1][y1 z1 x2 y2][z2 x3 y3 z3]. The weights of
;; 4 points are spread with shuffles to [w0 w0 w0 w1][w1 w1 w2 w2][w2 w3 w3 w3] and Δ is kept as
;; [ex ey ez ex][ey ez ex ey][ez ex ey ez]. The SoA normals x, y, z are interleaved by swizzling
;; each (x→[x0 x3 x2 x1], y→[y1 y0 y3 y2], z→[z2 z1 z0 z3]) and blending lane-wise: every
;; shuffle is a one-operand 32-bit swizzle or a lane-wise blend, patterns V8 has single x64
;; instructions for (pshufd, blends).
(module
  (import "env" "memory" (memory 1))

  ;; pos += (wx·wy·wz)·Δ for nb/4 points.
  (func (export "dragPositions")
    (param $nb i32) (param $wx i32) (param $wy i32) (param $wz i32) (param $pos i32)
    (param $ex f32) (param $ey f32) (param $ez f32)
    (local $po i32)                          ;; SoA byte offset (16 per iteration)
    (local $pp i32)                          ;; interleaved pointer (48 per iteration)
    (local $w v128) (local $d0 v128) (local $d1 v128) (local $d2 v128)

    (local.set $d0 (f32x4.replace_lane 2 (f32x4.replace_lane 1
      (f32x4.splat (local.get $ex)) (local.get $ey)) (local.get $ez)))
    (local.set $d1 (f32x4.replace_lane 2 (f32x4.replace_lane 1
      (f32x4.splat (local.get $ey)) (local.get $ez)) (local.get $ex)))
    (local.set $d2 (f32x4.replace_lane 2 (f32x4.replace_lane 1
      (f32x4.splat (local.get $ez)) (local.get $ex)) (local.get $ey)))
    (local.set $po (i32.const 0))
    (local.set $pp (local.get $pos))
    (loop $points
      (local.set $w (f32x4.mul
        (f32x4.mul (v128.load (i32.add (local.get $wx) (local.get $po)))
                   (v128.load (i32.add (local.get $wy) (local.get $po))))
        (v128.load (i32.add (local.get $wz) (local.get $po)))))
      (v128.store (local.get $pp) (f32x4.add (v128.load (local.get $pp)) (f32x4.mul
        (i8x16.shuffle 0 1 2 3 0 1 2 3 0 1 2 3 4 5 6 7 (local.get $w) (local.get $w))
        (local.get $d0))))
      (v128.store offset=16 (local.get $pp) (f32x4.add (v128.load offset=16 (local.get $pp)) (f32x4.mul
        (i8x16.shuffle 4 5 6 7 4 5 6 7 8 9 10 11 8 9 10 11 (local.get $w) (local.get $w))
        (local.get $d1))))
      (v128.store offset=32 (local.get $pp) (f32x4.add (v128.load offset=32 (local.get $pp)) (f32x4.mul
        (i8x16.shuffle 8 9 10 11 12 13 14 15 12 13 14 15 12 13 14 15 (local.get $w) (local.get $w))
        (local.get $d2))))
      (local.set $pp (i32.add (local.get $pp) (i32.const 48)))
      (local.set $po (i32.add (local.get $po) (i32.const 16)))
      (br_if $points (i32.ne (local.get $po) (local.get $nb)))))

  ;; Positions and Jacobians for nb/4 points; with $write ≠ 0 also detJ and the normals.
  ;; dragWithNormals takes one M for every point (a box: m0..m8); dragWithPointDuals reads each
  ;; point's M from $mp, in groups of 4 points: 9 vectors [M_r of points 4g..4g+3], r = 0..8
  ;; (144 bytes a group). {{ONE}} / {{EACH}} comment out the other variant's lines.
  ;; @template dragNormals NAME ONE EACH
  (func (export "{{NAME}}")
    (param $nb i32) (param $sb i32)
    (param $wx i32) (param $wy i32) (param $wz i32) (param $dx i32) (param $dy i32) (param $dz i32)
    (param $pos i32) (param $J i32) (param $rn i32) (param $nrm i32) (param $det i32)
    (param $ex f32) (param $ey f32) (param $ez f32)
    {{ONE}}(param $m0 f32) (param $m1 f32) (param $m2 f32) (param $m3 f32) (param $m4 f32)
    {{ONE}}(param $m5 f32) (param $m6 f32) (param $m7 f32) (param $m8 f32)
    {{EACH}}(param $mp i32)
    (param $write i32)
    (local $po i32) (local $p3 i32)          ;; SoA byte offset (16 per iteration), interleaved (48)
    (local $q i32)                           ;; scratch address
    (local $j0 i32) (local $j1 i32) (local $j2 i32) (local $j3 i32) (local $j4 i32)
    (local $j5 i32) (local $j6 i32) (local $j7 i32) (local $j8 i32)   ;; J row pointers
    (local $r0 i32) (local $r1 i32) (local $r2 i32)                   ;; rest-normal rows
    (local $d0 v128) (local $d1 v128) (local $d2 v128)                ;; Δ patterns (interleaved)
    (local $vx v128) (local $vy v128) (local $vz v128)                ;; Δ splats
    (local $M0 v128) (local $M1 v128) (local $M2 v128) (local $M3 v128) (local $M4 v128)
    (local $M5 v128) (local $M6 v128) (local $M7 v128) (local $M8 v128)
    (local $a v128) (local $b v128) (local $c v128) (local $bc v128) (local $w v128)
    (local $gs v128) (local $gt v128) (local $gu v128)
    (local $h0 v128) (local $h1 v128) (local $h2 v128)
    (local $A0 v128) (local $A1 v128) (local $A2 v128)
    (local $B0 v128) (local $B1 v128) (local $B2 v128)
    (local $C0 v128) (local $C1 v128) (local $C2 v128)
    (local $x v128) (local $y v128) (local $z v128)
    (local $t0 v128) (local $t1 v128) (local $t2 v128) (local $n v128)

    (local.set $d0 (f32x4.replace_lane 2 (f32x4.replace_lane 1
      (f32x4.splat (local.get $ex)) (local.get $ey)) (local.get $ez)))
    (local.set $d1 (f32x4.replace_lane 2 (f32x4.replace_lane 1
      (f32x4.splat (local.get $ey)) (local.get $ez)) (local.get $ex)))
    (local.set $d2 (f32x4.replace_lane 2 (f32x4.replace_lane 1
      (f32x4.splat (local.get $ez)) (local.get $ex)) (local.get $ey)))
    (local.set $vx (f32x4.splat (local.get $ex)))
    (local.set $vy (f32x4.splat (local.get $ey)))
    (local.set $vz (f32x4.splat (local.get $ez)))
    {{ONE}}(local.set $M0 (f32x4.splat (local.get $m0))) (local.set $M1 (f32x4.splat (local.get $m1)))
    {{ONE}}(local.set $M2 (f32x4.splat (local.get $m2))) (local.set $M3 (f32x4.splat (local.get $m3)))
    {{ONE}}(local.set $M4 (f32x4.splat (local.get $m4))) (local.set $M5 (f32x4.splat (local.get $m5)))
    {{ONE}}(local.set $M6 (f32x4.splat (local.get $m6))) (local.set $M7 (f32x4.splat (local.get $m7)))
    {{ONE}}(local.set $M8 (f32x4.splat (local.get $m8)))
    (local.set $j0 (local.get $J))
    (local.set $j1 (i32.add (local.get $j0) (local.get $sb)))
    (local.set $j2 (i32.add (local.get $j1) (local.get $sb)))
    (local.set $j3 (i32.add (local.get $j2) (local.get $sb)))
    (local.set $j4 (i32.add (local.get $j3) (local.get $sb)))
    (local.set $j5 (i32.add (local.get $j4) (local.get $sb)))
    (local.set $j6 (i32.add (local.get $j5) (local.get $sb)))
    (local.set $j7 (i32.add (local.get $j6) (local.get $sb)))
    (local.set $j8 (i32.add (local.get $j7) (local.get $sb)))
    (local.set $r0 (local.get $rn))
    (local.set $r1 (i32.add (local.get $r0) (local.get $sb)))
    (local.set $r2 (i32.add (local.get $r1) (local.get $sb)))
    (local.set $po (i32.const 0))
    (local.set $p3 (i32.const 0))

    (if (i32.eqz (local.get $write))
      (then
        ;; positions and J only (every moved point but the last of a step). In the J stores the
        ;; address operand comes first, so it is the one that sets $q (operands run in order).
        (loop $points
          ;; this point group's duals: 9 vectors, entry r at offset 16·r
          {{EACH}}(local.set $M0 (v128.load offset=0 (local.get $mp))) (local.set $M1 (v128.load offset=16 (local.get $mp))) (local.set $M2 (v128.load offset=32 (local.get $mp)))
          {{EACH}}(local.set $M3 (v128.load offset=48 (local.get $mp))) (local.set $M4 (v128.load offset=64 (local.get $mp))) (local.set $M5 (v128.load offset=80 (local.get $mp)))
          {{EACH}}(local.set $M6 (v128.load offset=96 (local.get $mp))) (local.set $M7 (v128.load offset=112 (local.get $mp))) (local.set $M8 (v128.load offset=128 (local.get $mp)))
          {{EACH}}(local.set $mp (i32.add (local.get $mp) (i32.const 144)))
          (local.set $a (v128.load (i32.add (local.get $wx) (local.get $po))))
          (local.set $b (v128.load (i32.add (local.get $wy) (local.get $po))))
          (local.set $c (v128.load (i32.add (local.get $wz) (local.get $po))))
          (local.set $bc (f32x4.mul (local.get $b) (local.get $c)))
          (local.set $w (f32x4.mul (local.get $a) (local.get $bc)))
          (local.set $q (i32.add (local.get $pos) (local.get $p3)))
          (v128.store (local.get $q) (f32x4.add (v128.load (local.get $q)) (f32x4.mul
            (i8x16.shuffle 0 1 2 3 0 1 2 3 0 1 2 3 4 5 6 7 (local.get $w) (local.get $w))
            (local.get $d0))))
          (v128.store offset=16 (local.get $q) (f32x4.add (v128.load offset=16 (local.get $q)) (f32x4.mul
            (i8x16.shuffle 4 5 6 7 4 5 6 7 8 9 10 11 8 9 10 11 (local.get $w) (local.get $w))
            (local.get $d1))))
          (v128.store offset=32 (local.get $q) (f32x4.add (v128.load offset=32 (local.get $q)) (f32x4.mul
            (i8x16.shuffle 8 9 10 11 12 13 14 15 12 13 14 15 12 13 14 15 (local.get $w) (local.get $w))
            (local.get $d2))))
          ;; ∇w in (s,t,u), then h = Mᵀ·that
          (local.set $gs (f32x4.mul (v128.load (i32.add (local.get $dx) (local.get $po))) (local.get $bc)))
          (local.set $gt (f32x4.mul (f32x4.mul (local.get $a)
            (v128.load (i32.add (local.get $dy) (local.get $po)))) (local.get $c)))
          (local.set $gu (f32x4.mul (f32x4.mul (local.get $a) (local.get $b))
            (v128.load (i32.add (local.get $dz) (local.get $po)))))
          (local.set $h0 (f32x4.add (f32x4.add (f32x4.mul (local.get $gs) (local.get $M0))
            (f32x4.mul (local.get $gt) (local.get $M3))) (f32x4.mul (local.get $gu) (local.get $M6))))
          (local.set $h1 (f32x4.add (f32x4.add (f32x4.mul (local.get $gs) (local.get $M1))
            (f32x4.mul (local.get $gt) (local.get $M4))) (f32x4.mul (local.get $gu) (local.get $M7))))
          (local.set $h2 (f32x4.add (f32x4.add (f32x4.mul (local.get $gs) (local.get $M2))
            (f32x4.mul (local.get $gt) (local.get $M5))) (f32x4.mul (local.get $gu) (local.get $M8))))
          ;; J columns: a += Δ·h0, b += Δ·h1, c += Δ·h2
          (v128.store (local.tee $q (i32.add (local.get $j0) (local.get $po)))
            (f32x4.add (v128.load (local.get $q))
            (f32x4.mul (local.get $vx) (local.get $h0))))
          (v128.store (local.tee $q (i32.add (local.get $j1) (local.get $po)))
            (f32x4.add (v128.load (local.get $q))
            (f32x4.mul (local.get $vy) (local.get $h0))))
          (v128.store (local.tee $q (i32.add (local.get $j2) (local.get $po)))
            (f32x4.add (v128.load (local.get $q))
            (f32x4.mul (local.get $vz) (local.get $h0))))
          (v128.store (local.tee $q (i32.add (local.get $j3) (local.get $po)))
            (f32x4.add (v128.load (local.get $q))
            (f32x4.mul (local.get $vx) (local.get $h1))))
          (v128.store (local.tee $q (i32.add (local.get $j4) (local.get $po)))
            (f32x4.add (v128.load (local.get $q))
            (f32x4.mul (local.get $vy) (local.get $h1))))
          (v128.store (local.tee $q (i32.add (local.get $j5) (local.get $po)))
            (f32x4.add (v128.load (local.get $q))
            (f32x4.mul (local.get $vz) (local.get $h1))))
          (v128.store (local.tee $q (i32.add (local.get $j6) (local.get $po)))
            (f32x4.add (v128.load (local.get $q))
            (f32x4.mul (local.get $vx) (local.get $h2))))
          (v128.store (local.tee $q (i32.add (local.get $j7) (local.get $po)))
            (f32x4.add (v128.load (local.get $q))
            (f32x4.mul (local.get $vy) (local.get $h2))))
          (v128.store (local.tee $q (i32.add (local.get $j8) (local.get $po)))
            (f32x4.add (v128.load (local.get $q))
            (f32x4.mul (local.get $vz) (local.get $h2))))
          (local.set $po (i32.add (local.get $po) (i32.const 16)))
          (local.set $p3 (i32.add (local.get $p3) (i32.const 48)))
          (br_if $points (i32.ne (local.get $po) (local.get $nb)))))
      (else
        ;; the same, then detJ and the normals
        (loop $points
          ;; this point group's duals: 9 vectors, entry r at offset 16·r
          {{EACH}}(local.set $M0 (v128.load offset=0 (local.get $mp))) (local.set $M1 (v128.load offset=16 (local.get $mp))) (local.set $M2 (v128.load offset=32 (local.get $mp)))
          {{EACH}}(local.set $M3 (v128.load offset=48 (local.get $mp))) (local.set $M4 (v128.load offset=64 (local.get $mp))) (local.set $M5 (v128.load offset=80 (local.get $mp)))
          {{EACH}}(local.set $M6 (v128.load offset=96 (local.get $mp))) (local.set $M7 (v128.load offset=112 (local.get $mp))) (local.set $M8 (v128.load offset=128 (local.get $mp)))
          {{EACH}}(local.set $mp (i32.add (local.get $mp) (i32.const 144)))
          (local.set $a (v128.load (i32.add (local.get $wx) (local.get $po))))
          (local.set $b (v128.load (i32.add (local.get $wy) (local.get $po))))
          (local.set $c (v128.load (i32.add (local.get $wz) (local.get $po))))
          (local.set $bc (f32x4.mul (local.get $b) (local.get $c)))
          (local.set $w (f32x4.mul (local.get $a) (local.get $bc)))
          (local.set $q (i32.add (local.get $pos) (local.get $p3)))
          (v128.store (local.get $q) (f32x4.add (v128.load (local.get $q)) (f32x4.mul
            (i8x16.shuffle 0 1 2 3 0 1 2 3 0 1 2 3 4 5 6 7 (local.get $w) (local.get $w))
            (local.get $d0))))
          (v128.store offset=16 (local.get $q) (f32x4.add (v128.load offset=16 (local.get $q)) (f32x4.mul
            (i8x16.shuffle 4 5 6 7 4 5 6 7 8 9 10 11 8 9 10 11 (local.get $w) (local.get $w))
            (local.get $d1))))
          (v128.store offset=32 (local.get $q) (f32x4.add (v128.load offset=32 (local.get $q)) (f32x4.mul
            (i8x16.shuffle 8 9 10 11 12 13 14 15 12 13 14 15 12 13 14 15 (local.get $w) (local.get $w))
            (local.get $d2))))
          ;; ∇w in (s,t,u), then h = Mᵀ·that
          (local.set $gs (f32x4.mul (v128.load (i32.add (local.get $dx) (local.get $po))) (local.get $bc)))
          (local.set $gt (f32x4.mul (f32x4.mul (local.get $a)
            (v128.load (i32.add (local.get $dy) (local.get $po)))) (local.get $c)))
          (local.set $gu (f32x4.mul (f32x4.mul (local.get $a) (local.get $b))
            (v128.load (i32.add (local.get $dz) (local.get $po)))))
          (local.set $h0 (f32x4.add (f32x4.add (f32x4.mul (local.get $gs) (local.get $M0))
            (f32x4.mul (local.get $gt) (local.get $M3))) (f32x4.mul (local.get $gu) (local.get $M6))))
          (local.set $h1 (f32x4.add (f32x4.add (f32x4.mul (local.get $gs) (local.get $M1))
            (f32x4.mul (local.get $gt) (local.get $M4))) (f32x4.mul (local.get $gu) (local.get $M7))))
          (local.set $h2 (f32x4.add (f32x4.add (f32x4.mul (local.get $gs) (local.get $M2))
            (f32x4.mul (local.get $gt) (local.get $M5))) (f32x4.mul (local.get $gu) (local.get $M8))))
          ;; J columns: a += Δ·h0, b += Δ·h1, c += Δ·h2
          (local.set $A0 (f32x4.add (v128.load (local.tee $q (i32.add (local.get $j0) (local.get $po))))
            (f32x4.mul (local.get $vx) (local.get $h0))))
          (v128.store (local.get $q) (local.get $A0))
          (local.set $A1 (f32x4.add (v128.load (local.tee $q (i32.add (local.get $j1) (local.get $po))))
            (f32x4.mul (local.get $vy) (local.get $h0))))
          (v128.store (local.get $q) (local.get $A1))
          (local.set $A2 (f32x4.add (v128.load (local.tee $q (i32.add (local.get $j2) (local.get $po))))
            (f32x4.mul (local.get $vz) (local.get $h0))))
          (v128.store (local.get $q) (local.get $A2))
          (local.set $B0 (f32x4.add (v128.load (local.tee $q (i32.add (local.get $j3) (local.get $po))))
            (f32x4.mul (local.get $vx) (local.get $h1))))
          (v128.store (local.get $q) (local.get $B0))
          (local.set $B1 (f32x4.add (v128.load (local.tee $q (i32.add (local.get $j4) (local.get $po))))
            (f32x4.mul (local.get $vy) (local.get $h1))))
          (v128.store (local.get $q) (local.get $B1))
          (local.set $B2 (f32x4.add (v128.load (local.tee $q (i32.add (local.get $j5) (local.get $po))))
            (f32x4.mul (local.get $vz) (local.get $h1))))
          (v128.store (local.get $q) (local.get $B2))
          (local.set $C0 (f32x4.add (v128.load (local.tee $q (i32.add (local.get $j6) (local.get $po))))
            (f32x4.mul (local.get $vx) (local.get $h2))))
          (v128.store (local.get $q) (local.get $C0))
          (local.set $C1 (f32x4.add (v128.load (local.tee $q (i32.add (local.get $j7) (local.get $po))))
            (f32x4.mul (local.get $vy) (local.get $h2))))
          (v128.store (local.get $q) (local.get $C1))
          (local.set $C2 (f32x4.add (v128.load (local.tee $q (i32.add (local.get $j8) (local.get $po))))
            (f32x4.mul (local.get $vz) (local.get $h2))))
          (v128.store (local.get $q) (local.get $C2))
          ;; b×c, detJ = a·(b×c); n' accumulates n0·(b×c) + n1·(c×a) + n2·(a×b)
          (local.set $t0 (f32x4.sub (f32x4.mul (local.get $B1) (local.get $C2)) (f32x4.mul (local.get $B2) (local.get $C1))))
          (local.set $t1 (f32x4.sub (f32x4.mul (local.get $B2) (local.get $C0)) (f32x4.mul (local.get $B0) (local.get $C2))))
          (local.set $t2 (f32x4.sub (f32x4.mul (local.get $B0) (local.get $C1)) (f32x4.mul (local.get $B1) (local.get $C0))))
          (v128.store (i32.add (local.get $det) (local.get $po)) (f32x4.add (f32x4.add
            (f32x4.mul (local.get $A0) (local.get $t0)) (f32x4.mul (local.get $A1) (local.get $t1)))
            (f32x4.mul (local.get $A2) (local.get $t2))))
          (local.set $n (v128.load (i32.add (local.get $r0) (local.get $po))))
          (local.set $x (f32x4.mul (local.get $n) (local.get $t0)))
          (local.set $y (f32x4.mul (local.get $n) (local.get $t1)))
          (local.set $z (f32x4.mul (local.get $n) (local.get $t2)))
          ;; c×a
          (local.set $t0 (f32x4.sub (f32x4.mul (local.get $C1) (local.get $A2)) (f32x4.mul (local.get $C2) (local.get $A1))))
          (local.set $t1 (f32x4.sub (f32x4.mul (local.get $C2) (local.get $A0)) (f32x4.mul (local.get $C0) (local.get $A2))))
          (local.set $t2 (f32x4.sub (f32x4.mul (local.get $C0) (local.get $A1)) (f32x4.mul (local.get $C1) (local.get $A0))))
          (local.set $n (v128.load (i32.add (local.get $r1) (local.get $po))))
          (local.set $x (f32x4.add (local.get $x) (f32x4.mul (local.get $n) (local.get $t0))))
          (local.set $y (f32x4.add (local.get $y) (f32x4.mul (local.get $n) (local.get $t1))))
          (local.set $z (f32x4.add (local.get $z) (f32x4.mul (local.get $n) (local.get $t2))))
          ;; a×b
          (local.set $t0 (f32x4.sub (f32x4.mul (local.get $A1) (local.get $B2)) (f32x4.mul (local.get $A2) (local.get $B1))))
          (local.set $t1 (f32x4.sub (f32x4.mul (local.get $A2) (local.get $B0)) (f32x4.mul (local.get $A0) (local.get $B2))))
          (local.set $t2 (f32x4.sub (f32x4.mul (local.get $A0) (local.get $B1)) (f32x4.mul (local.get $A1) (local.get $B0))))
          (local.set $n (v128.load (i32.add (local.get $r2) (local.get $po))))
          (local.set $x (f32x4.add (local.get $x) (f32x4.mul (local.get $n) (local.get $t0))))
          (local.set $y (f32x4.add (local.get $y) (f32x4.mul (local.get $n) (local.get $t1))))
          (local.set $z (f32x4.add (local.get $z) (f32x4.mul (local.get $n) (local.get $t2))))
          ;; 1/|n'|, 0 where |n'| is 0 (or NaN)
          (local.set $n (f32x4.sqrt (f32x4.add (f32x4.add (f32x4.mul (local.get $x) (local.get $x))
            (f32x4.mul (local.get $y) (local.get $y))) (f32x4.mul (local.get $z) (local.get $z)))))
          (local.set $n (v128.and (f32x4.div (v128.const f32x4 1 1 1 1) (local.get $n))
            (f32x4.gt (local.get $n) (v128.const f32x4 0 0 0 0))))
          ;; scale and swizzle: x→[x0 x3 x2 x1], y→[y1 y0 y3 y2], z→[z2 z1 z0 z3]
          (local.set $x (i8x16.shuffle 0 1 2 3 12 13 14 15 8 9 10 11 4 5 6 7
            (local.tee $x (f32x4.mul (local.get $x) (local.get $n))) (local.get $x)))
          (local.set $y (i8x16.shuffle 4 5 6 7 0 1 2 3 12 13 14 15 8 9 10 11
            (local.tee $y (f32x4.mul (local.get $y) (local.get $n))) (local.get $y)))
          (local.set $z (i8x16.shuffle 8 9 10 11 4 5 6 7 0 1 2 3 12 13 14 15
            (local.tee $z (f32x4.mul (local.get $z) (local.get $n))) (local.get $z)))
          ;; lane-wise blends: [x y z x] [y z x y] [z x y z]
          (local.set $q (i32.add (local.get $nrm) (local.get $p3)))
          (v128.store (local.get $q) (i8x16.shuffle 0 1 2 3 20 21 22 23 8 9 10 11 12 13 14 15
            (i8x16.shuffle 0 1 2 3 4 5 6 7 24 25 26 27 12 13 14 15 (local.get $x) (local.get $z))
            (local.get $y)))
          (v128.store offset=16 (local.get $q) (i8x16.shuffle 0 1 2 3 20 21 22 23 8 9 10 11 12 13 14 15
            (i8x16.shuffle 0 1 2 3 4 5 6 7 24 25 26 27 12 13 14 15 (local.get $y) (local.get $x))
            (local.get $z)))
          (v128.store offset=32 (local.get $q) (i8x16.shuffle 0 1 2 3 20 21 22 23 8 9 10 11 12 13 14 15
            (i8x16.shuffle 0 1 2 3 4 5 6 7 24 25 26 27 12 13 14 15 (local.get $z) (local.get $y))
            (local.get $x)))
          (local.set $po (i32.add (local.get $po) (i32.const 16)))
          (local.set $p3 (i32.add (local.get $p3) (i32.const 48)))
          (br_if $points (i32.ne (local.get $po) (local.get $nb)))))))
  ;; @end
  ;; @expand dragNormals dragWithNormals |  | ;;
  ;; @expand dragNormals dragWithPointDuals | ;; | 
)
