; shelf_pick_place: pick items from places on a table and a shelf and put them on others.
;
; Each place holds one item. An item is grasped from its right side (the right hand's palm
; to the left, fingers forward), lifted, carried above another place with the shoulder
; turning about the vertical, and put down; the hand then goes home.
; The pre-grasp fixes the swivel angle too (45 deg, the elbow half out): grasp and lift keep
; it, and from 45 deg both COMAN and Centauro grasp and lift at every place of the problems.
; The hand never touches what it handles: the arm keeps a clearance (5 mm) from every body it
; does not hold, so the grasp closes to 1 cm of the item (the fingers' last centimetre is not
; modelled), and put-down stops 5 mm above the place (the item is let go there).
;   reach-item   II   {Pw Ow theta_sw}             void         to the pre-grasp, beside the item
;   grasp        I    void                         {Pw linear}  2 cm leftwards; grasps the item
;   lift         I    void                         {Pw linear}  8 cm up; carries the item
;   transfer     V    {Pw Ow}                      {Os, soft}   above the target place; carries
;   put-down     I    void                         {Pw linear}  7.5 cm down; carries, releases
;   retreat      III  {Pw Ow // Os}                void         home, upper arm by the torso
;
; A place the hand cannot bring an item to (transfer fails for any cause) becomes
; (out-of-reach ?to), and transfer needs (not (out-of-reach ?to)): the planner then uses
; another free place where the goal leaves it the choice (the buffer of problem swap).
;
; What the annotations assume of the scene. Frame: the arm's base frame, z up, x forward,
; y to the robot's left; metres and radians; a Pw goal is the wrist centre's target point.
;   position(?x)          the centre of object ?x (items; places are regions on a surface)
;   top(?x)               the centre of the top face of ?x (of a place: the surface point)
;   side(?x, [dx,dy,dz])  the centre of the face of ?x in that direction
;   home                  named pose: the hand's rest pose (fields .position, .Ow)
;   hand.depth            number [m]: wrist centre to the palm's surface, along -p
;   hand.length           number [m]: wrist centre to the palm's centre, along f
; Items and places are scene objects named as in the problems (cup, can, table-left, ...).

(define (domain shelf_pick_place)
  (:requirements :strips :typing :negative-preconditions)
  (:types item place - object)
  (:predicates
    (at ?i - item ?p - place)
    (free ?p - place)
    (hand-empty)
    (hand-home)
    (pregrasp ?i - item)
    (holding ?i - item)
    (lifted ?i - item)
    (hand-above ?p - place)
    (out-of-reach ?p - place))

  (:action reach-item
    :parameters (?i - item ?p - place)
    ;; @gc {Pw Ow theta_sw^g(
    ;;        Pw=side(?i, [0, -1, 0]) - (hand.depth + 0.03) * [0, 1, 0] - hand.length * [1, 0, 0],
    ;;        Ow=(f=[1, 0, 0], p=[0, 1, 0]),
    ;;        theta_sw=45deg)}
    :precondition (and (hand-home) (hand-empty) (at ?i ?p))
    :effect (and (not (hand-home)) (pregrasp ?i)))

  (:action grasp
    :parameters (?i - item)
    ;; @pc {Pw Ow theta_sw^p(Pw=(linear, d=[0, 1, 0], S=0.02), Ow=void, theta_sw=void)}
    ;; @grasps ?i
    :precondition (pregrasp ?i)
    :effect (and (not (pregrasp ?i)) (not (hand-empty)) (holding ?i)))

  (:action lift
    :parameters (?i - item ?p - place)
    ;; @pc {Pw Ow theta_sw^p(Pw=(linear, d=[0, 0, 1], S=0.08), Ow=void, theta_sw=void)}
    ;; @carries ?i
    :precondition (and (holding ?i) (at ?i ?p))
    :effect (and (not (at ?i ?p)) (free ?p) (lifted ?i) (hand-above ?p)))

  (:action transfer
    :parameters (?i - item ?from - place ?to - place)
    ;; @gc {Pw Ow^g(
    ;;        Pw=top(?to) + (top(?i) - position(?i)) + (side(?i, [0, -1, 0]) - position(?i))
    ;;           + [0, 0, 0.08] - (hand.depth + 0.01) * [0, 1, 0] - hand.length * [1, 0, 0],
    ;;        Ow=(f=[1, 0, 0], p=[0, 1, 0]))}
    ;; @pc {Os^p(rotation, axis=z_b), soft}
    ;; @carries ?i
    ;; @on-failure any => (out-of-reach ?to)
    :precondition (and (lifted ?i) (hand-above ?from) (free ?to) (not (out-of-reach ?to)))
    :effect (and (not (hand-above ?from)) (hand-above ?to)))

  (:action put-down
    :parameters (?i - item ?p - place)
    ;; @pc {Pw Ow theta_sw^p(Pw=(linear, d=[0, 0, -1], S=0.075), Ow=void, theta_sw=void)}
    ;; @carries ?i
    ;; @releases ?i
    :precondition (and (lifted ?i) (hand-above ?p) (free ?p))
    :effect (and (not (lifted ?i)) (not (holding ?i)) (hand-empty)
                 (at ?i ?p) (not (free ?p))))

  (:action retreat
    :parameters (?p - place)
    ;; @gc {Pw Ow^g(Pw=home.position, Ow=home.Ow) // Os^g(r=[0, 0, -1], l=[0, 1, 0])}
    :precondition (and (hand-above ?p) (hand-empty))
    :effect (and (not (hand-above ?p)) (hand-home)))
)
