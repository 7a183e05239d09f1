# Table 4: the eight linear-angular conditions of lambda = 5.
kind: linear_angular_conditions
entries:
  - {id: lin-1, number: 1, name: Plane on elliptic torus, source: Table 4.1}
  - {id: lin-2, number: 2, name: Elliptic torus on plane, source: Table 4.2}
  - {id: lin-3, number: 3, name: Sphere on elliptic torus, source: Table 4.3}
  - {id: lin-4, number: 4, name: Elliptic torus on sphere, source: Table 4.4}
  - {id: lin-5, number: 5, name: "Sphere on torus (perpendicular axes)", source: Table 4.5}
  - {id: lin-6, number: 6, name: "Torus on sphere (perpendicular axes)", source: Table 4.6}
  - {id: lin-7, number: 7, name: Elliptic torus on elliptic torus, source: Table 4.7}
  - {id: lin-8, number: 8, name: "Elliptic torus on elliptic torus, two axes intersecting", source: Table 4.8}
