;; glmx batch kernels: the nearest watertight ray–triangle hit on an indexed mesh, WebAssembly
;; SIMD (f32x4), four triangles at a time.
;;
;; Module fields only: scripts/build-wasm.mjs joins the .wat files of src/batch/ into one
;; module (see vectors.wat). Byte addresses; src/batch/raycast.ts lays out the scratch memory.
;;
;; The test is Woop, Benthin and Wald's (as raycast.ts's js path), in float32: $shearVertices
;; shears every vertex once per ray, so the two triangles of a shared edge compute its edge
;; function from the same float32 values and get it exactly negated. An edge function that is
;; 0 in float32 is recomputed in float64 from the same float32 values (each product exact, so
;; its sign is exact), then the js path's tie-break applies ($triangleExact); only the zero
;; edges are recomputed, so that every edge's sign is the same in all its triangles.
;;
;; $ray (48 bytes): an i8x16.swizzle mask taking a position [x, y, z, _] to [kx, ky, kz, 0],
;; the origin [ox, oy, oz, 0] and the shear [sx, sy, 0, 0] in that order (permuted).
;; $best (144 bytes): per lane, the nearest hit's t (f32x4) and triangle (i32x4, −1 for none) at
;; 0 and 16 (raycast.ts recomputes the winner's weights from its sheared vertices); then the
;; float64 slot of $triangleExact: t at 96, the triangle at 104 (i32), u, v, w, det at 112 … 136.

  ;; Each vertex [x, y, z] (12 bytes at $src, read as 16: 4 bytes past the last are read) to
  ;; [x − ox − sx (z − oz), y − oy − sy (z − oz), z − oz, 0] (16 bytes at $dst), permuted.
  (func (export "shearVertices") (param $src i32) (param $dst i32) (param $n i32) (param $ray i32)
    (local $mask v128) (local $o v128) (local $s v128) (local $q v128)
    (local.set $mask (v128.load offset=0 (local.get $ray)))
    (local.set $o (v128.load offset=16 (local.get $ray)))
    (local.set $s (v128.load offset=32 (local.get $ray)))
    (block $done
      (loop $next
        (br_if $done (i32.le_s (local.get $n) (i32.const 0)))
        (local.set $q (f32x4.sub (i8x16.swizzle (v128.load (local.get $src)) (local.get $mask)) (local.get $o)))
        (v128.store (local.get $dst)
          (f32x4.sub (local.get $q)
            (f32x4.mul (local.get $s)
              (i8x16.shuffle 8 9 10 11 8 9 10 11 8 9 10 11 8 9 10 11 (local.get $q) (local.get $q)))))
        (local.set $src (i32.add (local.get $src) (i32.const 12)))
        (local.set $dst (i32.add (local.get $dst) (i32.const 16)))
        (local.set $n (i32.sub (local.get $n) (i32.const 1)))
        (br $next))))

  ;; An edge function px qy − py qx: float32, and where that is 0, float64 (exact products).
  (func $edgeExact (param $px f32) (param $py f32) (param $qx f32) (param $qy f32) (result f64)
    (local $e f32)
    (local.set $e (f32.sub (f32.mul (local.get $px) (local.get $qy)) (f32.mul (local.get $py) (local.get $qx))))
    (if (result f64) (f32.ne (local.get $e) (f32.const 0))
      (then (f64.promote_f32 (local.get $e)))
      (else
        (f64.sub
          (f64.mul (f64.promote_f32 (local.get $px)) (f64.promote_f32 (local.get $qy)))
          (f64.mul (f64.promote_f32 (local.get $py)) (f64.promote_f32 (local.get $qx)))))))

  ;; The tie-break of a zero edge function from p to q (raycast.ts): kept where
  ;; sign · (qy − py, or px − qx where that is 0) > 0.
  (func $tieKept (param $sign f64) (param $px f32) (param $py f32) (param $qx f32) (param $qy f32) (result i32)
    (local $e f64)
    (local.set $e (f64.sub (f64.promote_f32 (local.get $qy)) (f64.promote_f32 (local.get $py))))
    (if (f64.eq (local.get $e) (f64.const 0))
      (then (local.set $e (f64.sub (f64.promote_f32 (local.get $px)) (f64.promote_f32 (local.get $qx))))))
    (f64.gt (f64.mul (local.get $sign) (local.get $e)) (f64.const 0)))

  ;; One triangle with a zero float32 edge function: the sheared vertices at $pa, $pb, $pc; a
  ;; hit nearer than the float64 slot's (strictly) replaces it.
  (func $triangleExact (param $tri i32) (param $pa i32) (param $pb i32) (param $pc i32) (param $sz f32) (param $best i32)
    (local $ax f32) (local $ay f32) (local $bx f32) (local $by f32) (local $cx f32) (local $cy f32)
    (local $u f64) (local $v f64) (local $w f64) (local $det f64) (local $sign f64) (local $ts f64) (local $t f64)
    (local.set $ax (f32.load offset=0 (local.get $pa)))
    (local.set $ay (f32.load offset=4 (local.get $pa)))
    (local.set $bx (f32.load offset=0 (local.get $pb)))
    (local.set $by (f32.load offset=4 (local.get $pb)))
    (local.set $cx (f32.load offset=0 (local.get $pc)))
    (local.set $cy (f32.load offset=4 (local.get $pc)))
    (local.set $u (call $edgeExact (local.get $cx) (local.get $cy) (local.get $bx) (local.get $by)))
    (local.set $v (call $edgeExact (local.get $ax) (local.get $ay) (local.get $cx) (local.get $cy)))
    (local.set $w (call $edgeExact (local.get $bx) (local.get $by) (local.get $ax) (local.get $ay)))
    (if (i32.and
          (i32.or (i32.or (f64.lt (local.get $u) (f64.const 0)) (f64.lt (local.get $v) (f64.const 0))) (f64.lt (local.get $w) (f64.const 0)))
          (i32.or (i32.or (f64.gt (local.get $u) (f64.const 0)) (f64.gt (local.get $v) (f64.const 0))) (f64.gt (local.get $w) (f64.const 0))))
      (then (return)))
    (local.set $det (f64.add (f64.add (local.get $u) (local.get $v)) (local.get $w)))
    (if (f64.eq (local.get $det) (f64.const 0)) (then (return)))
    (local.set $sign (select (f64.const 1) (f64.const -1) (f64.gt (local.get $det) (f64.const 0))))
    (if (f64.eq (local.get $u) (f64.const 0))
      (then (if (i32.eqz (call $tieKept (local.get $sign) (local.get $bx) (local.get $by) (local.get $cx) (local.get $cy))) (then (return)))))
    (if (f64.eq (local.get $v) (f64.const 0))
      (then (if (i32.eqz (call $tieKept (local.get $sign) (local.get $cx) (local.get $cy) (local.get $ax) (local.get $ay))) (then (return)))))
    (if (f64.eq (local.get $w) (f64.const 0))
      (then (if (i32.eqz (call $tieKept (local.get $sign) (local.get $ax) (local.get $ay) (local.get $bx) (local.get $by))) (then (return)))))
    (local.set $ts
      (f64.mul (f64.promote_f32 (local.get $sz))
        (f64.add
          (f64.add
            (f64.mul (local.get $u) (f64.promote_f32 (f32.load offset=8 (local.get $pa))))
            (f64.mul (local.get $v) (f64.promote_f32 (f32.load offset=8 (local.get $pb)))))
          (f64.mul (local.get $w) (f64.promote_f32 (f32.load offset=8 (local.get $pc)))))))
    (local.set $t (f64.div (local.get $ts) (local.get $det)))
    ;; t ≥ 0 (NaN fails), and nearer than the slot's
    (if (i32.eqz (f64.ge (local.get $t) (f64.const 0))) (then (return)))
    (if (i32.eqz (f64.lt (local.get $t) (f64.load offset=96 (local.get $best)))) (then (return)))
    (f64.store offset=96 (local.get $best) (local.get $t))
    (i32.store offset=104 (local.get $best) (local.get $tri))
    (f64.store offset=112 (local.get $best) (local.get $u))
    (f64.store offset=120 (local.get $best) (local.get $v))
    (f64.store offset=128 (local.get $best) (local.get $w))
    (f64.store offset=136 (local.get $best) (local.get $det)))

  ;; $groups groups of four triangles (three u32 vertex indices each, 48 bytes a group at
  ;; $indices) against the sheared vertices at $sheared (16 bytes each; an index ≥ $nv reads the
  ;; spare one after the last, which raycast.ts fills with NaN, so its triangles miss). The
  ;; vertices are gathered (one 16-byte load each) and transposed to SoA x, y, z of four
  ;; triangles; per lane, the nearest hit so far (t and triangle) is kept in $best (equal t: the
  ;; earlier). Shuffles are the unpack/move patterns that compile to single instructions.
  (func (export "raycast") (param $sheared i32) (param $indices i32) (param $groups i32) (param $nv i32) (param $sz f32) (param $best i32)
    (local $i0 v128) (local $i1 v128) (local $i2 v128) (local $nvs v128) (local $base v128)
    (local $v0 v128) (local $v1 v128) (local $v2 v128) (local $v3 v128) (local $t0 v128) (local $t1 v128)
    (local $ax v128) (local $ay v128) (local $az v128) (local $bx v128) (local $by v128) (local $bz v128)
    (local $cx v128) (local $cy v128) (local $cz v128)
    (local $u v128) (local $v v128) (local $w v128) (local $t v128) (local $zero v128)
    (local $iszero v128) (local $inside v128) (local $hit v128)
    (local $bt v128) (local $btri v128) (local $tri v128) (local $szs v128) (local $exact i32) (local $first i32)
    (local.set $nvs (i32x4.splat (local.get $nv)))
    (local.set $base (i32x4.splat (local.get $sheared)))
    (local.set $szs (f32x4.splat (local.get $sz)))
    (local.set $zero (v128.const f32x4 0 0 0 0))
    (local.set $bt (v128.load offset=0 (local.get $best)))
    (local.set $btri (v128.load offset=16 (local.get $best)))
    (local.set $tri (v128.const i32x4 0 1 2 3))
    (block $done
      (loop $next
        (br_if $done (i32.le_s (local.get $groups) (i32.const 0)))
        ;; the vertices' byte addresses: [a0 b0 c0 a1] [b1 c1 a2 b2] [c2 a3 b3 c3]
        (local.set $i0 (i32x4.add (i32x4.shl (i32x4.min_u (v128.load offset=0 (local.get $indices)) (local.get $nvs)) (i32.const 4)) (local.get $base)))
        (local.set $i1 (i32x4.add (i32x4.shl (i32x4.min_u (v128.load offset=16 (local.get $indices)) (local.get $nvs)) (i32.const 4)) (local.get $base)))
        (local.set $i2 (i32x4.add (i32x4.shl (i32x4.min_u (v128.load offset=32 (local.get $indices)) (local.get $nvs)) (i32.const 4)) (local.get $base)))
        ;; gather and transpose: [x y z 0] of four vertices to x, y and z vectors
        (local.set $v0 (v128.load (i32x4.extract_lane 0 (local.get $i0))))
        (local.set $v1 (v128.load (i32x4.extract_lane 3 (local.get $i0))))
        (local.set $v2 (v128.load (i32x4.extract_lane 2 (local.get $i1))))
        (local.set $v3 (v128.load (i32x4.extract_lane 1 (local.get $i2))))
        (local.set $t0 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $v0) (local.get $v1)))
        (local.set $t1 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $v2) (local.get $v3)))
        (local.set $ax (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $t0) (local.get $t1)))
        (local.set $ay (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $t0) (local.get $t1)))
        (local.set $az
          (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23
            (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $v0) (local.get $v1))
            (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $v2) (local.get $v3))))
        (local.set $v0 (v128.load (i32x4.extract_lane 1 (local.get $i0))))
        (local.set $v1 (v128.load (i32x4.extract_lane 0 (local.get $i1))))
        (local.set $v2 (v128.load (i32x4.extract_lane 3 (local.get $i1))))
        (local.set $v3 (v128.load (i32x4.extract_lane 2 (local.get $i2))))
        (local.set $t0 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $v0) (local.get $v1)))
        (local.set $t1 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $v2) (local.get $v3)))
        (local.set $bx (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $t0) (local.get $t1)))
        (local.set $by (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $t0) (local.get $t1)))
        (local.set $bz
          (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23
            (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $v0) (local.get $v1))
            (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $v2) (local.get $v3))))
        (local.set $v0 (v128.load (i32x4.extract_lane 2 (local.get $i0))))
        (local.set $v1 (v128.load (i32x4.extract_lane 1 (local.get $i1))))
        (local.set $v2 (v128.load (i32x4.extract_lane 0 (local.get $i2))))
        (local.set $v3 (v128.load (i32x4.extract_lane 3 (local.get $i2))))
        (local.set $t0 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $v0) (local.get $v1)))
        (local.set $t1 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $v2) (local.get $v3)))
        (local.set $cx (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $t0) (local.get $t1)))
        (local.set $cy (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $t0) (local.get $t1)))
        (local.set $cz
          (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23
            (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $v0) (local.get $v1))
            (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $v2) (local.get $v3))))
        ;; the edge functions, as raycast.ts's edge(c, b), edge(a, c), edge(b, a)
        (local.set $u (f32x4.sub (f32x4.mul (local.get $cx) (local.get $by)) (f32x4.mul (local.get $cy) (local.get $bx))))
        (local.set $v (f32x4.sub (f32x4.mul (local.get $ax) (local.get $cy)) (f32x4.mul (local.get $ay) (local.get $cx))))
        (local.set $w (f32x4.sub (f32x4.mul (local.get $bx) (local.get $ay)) (f32x4.mul (local.get $by) (local.get $ax))))
        ;; not of mixed signs: min < 0 < max (pmin/pmax, exact away from NaN; NaN edges pass here
        ;; and fail at t or in $triangleExact); most triangles stop here
        (local.set $inside
          (v128.not
            (v128.and
              (f32x4.lt (f32x4.pmin (f32x4.pmin (local.get $u) (local.get $v)) (local.get $w)) (local.get $zero))
              (f32x4.gt (f32x4.pmax (f32x4.pmax (local.get $u) (local.get $v)) (local.get $w)) (local.get $zero)))))
        (if (v128.any_true (local.get $inside))
          (then
            (local.set $t
              (f32x4.div
                (f32x4.mul (local.get $szs)
                  (f32x4.add
                    (f32x4.add (f32x4.mul (local.get $u) (local.get $az)) (f32x4.mul (local.get $v) (local.get $bz)))
                    (f32x4.mul (local.get $w) (local.get $cz))))
                (f32x4.add (f32x4.add (local.get $u) (local.get $v)) (local.get $w))))
            (local.set $iszero
              (v128.or (v128.or (f32x4.eq (local.get $u) (local.get $zero)) (f32x4.eq (local.get $v) (local.get $zero)))
                (f32x4.eq (local.get $w) (local.get $zero))))
            (local.set $hit
              (v128.andnot
                (v128.and (local.get $inside)
                  (v128.and (f32x4.ge (local.get $t) (local.get $zero)) (f32x4.lt (local.get $t) (local.get $bt))))
                (local.get $iszero)))
            (local.set $bt (v128.bitselect (local.get $t) (local.get $bt) (local.get $hit)))
            (local.set $btri (v128.bitselect (local.get $tri) (local.get $btri) (local.get $hit)))
            ;; triangles with a zero edge function (rays through edges and vertices): one at a time
            (local.set $exact (i32x4.bitmask (v128.and (local.get $inside) (local.get $iszero))))
            (if (local.get $exact)
              (then
                (local.set $first (i32x4.extract_lane 0 (local.get $tri)))
                (if (i32.and (local.get $exact) (i32.const 1))
                  (then (call $triangleExact (local.get $first)
                    (i32x4.extract_lane 0 (local.get $i0)) (i32x4.extract_lane 1 (local.get $i0)) (i32x4.extract_lane 2 (local.get $i0))
                    (local.get $sz) (local.get $best))))
                (if (i32.and (local.get $exact) (i32.const 2))
                  (then (call $triangleExact (i32.add (local.get $first) (i32.const 1))
                    (i32x4.extract_lane 3 (local.get $i0)) (i32x4.extract_lane 0 (local.get $i1)) (i32x4.extract_lane 1 (local.get $i1))
                    (local.get $sz) (local.get $best))))
                (if (i32.and (local.get $exact) (i32.const 4))
                  (then (call $triangleExact (i32.add (local.get $first) (i32.const 2))
                    (i32x4.extract_lane 2 (local.get $i1)) (i32x4.extract_lane 3 (local.get $i1)) (i32x4.extract_lane 0 (local.get $i2))
                    (local.get $sz) (local.get $best))))
                (if (i32.and (local.get $exact) (i32.const 8))
                  (then (call $triangleExact (i32.add (local.get $first) (i32.const 3))
                    (i32x4.extract_lane 1 (local.get $i2)) (i32x4.extract_lane 2 (local.get $i2)) (i32x4.extract_lane 3 (local.get $i2))
                    (local.get $sz) (local.get $best))))))))
        (local.set $tri (i32x4.add (local.get $tri) (v128.const i32x4 4 4 4 4)))
        (local.set $indices (i32.add (local.get $indices) (i32.const 48)))
        (local.set $groups (i32.sub (local.get $groups) (i32.const 1)))
        (br $next)))
    (v128.store offset=0 (local.get $best) (local.get $bt))
    (v128.store offset=16 (local.get $best) (local.get $btri)))
