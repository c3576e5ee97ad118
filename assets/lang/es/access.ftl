# access: es
# The views in words for a screen reader, the keys sheet, and the page's accessibility overlay.

## The views described (views/describe.rs); numbers come formatted

access-describe-arm = En t = { $time } s. { $runs }.
access-describe-arm-run = { $controller }: q = { $angles } rad, a { $error } rad de la referencia en la articulación { $joint }
access-describe-stopped = { $controller }: detenida (divergió en t = { $time } s: { $reason })
access-describe-no-run = Aún no hay ninguna ejecución.
# Between the runs' sentences.
access-describe-sentence-separator = {". "}
access-describe-plot = Valores en { $unit }, en t = { $time } s. { $runs }.
access-describe-plot-empty = En t = { $time } s no se dibuja ninguna línea.
access-describe-no-line = Aún no hay ninguna línea.
access-describe-plot-run = { $controller }: { $values }
# Between one run's values.
access-describe-value-separator = {"; "}
access-describe-value = { $value }, { $trend }
access-describe-named-value = { $what } { $value }, { $trend }
access-describe-joint = articulación { $joint }
# A plot's line (d, d_hat, a script's signal) at a joint.
access-describe-line-joint = { $line } articulación { $joint }
access-describe-rising = en aumento
access-describe-falling = en descenso
access-describe-steady = estable

## The key map (keys.rs): what each key does

access-key-play = reproducir o pausar
access-key-step = avanzar un periodo de control
access-key-reset = volver a t = 0
access-key-faster = el doble de velocidad
access-key-slower = la mitad de velocidad
access-key-escape-app = cancelar el clip que se está grabando; si no, cerrar la última ventana abierta
access-key-escape-text = cancelar el clip que se está grabando (y salir del campo)
access-key-sheet = esta hoja de teclas
access-key-target-up = mover el objetivo seguido hacia arriba
access-key-target-down = mover el objetivo seguido hacia abajo
access-key-target-left = mover el objetivo seguido hacia la izquierda
access-key-target-right = mover el objetivo seguido hacia la derecha
access-key-target-nearer = acercar el objetivo seguido (3D)
access-key-target-farther = alejar el objetivo seguido (3D)

## The keys sheet (workbench/keys_sheet.rs)

access-key-name-space = Espacio
access-key-name-right = Flecha derecha
access-key-name-backspace = Retroceso
access-key-name-escape = Esc
access-keys-free = Sin nada con el foco (o con la vista del brazo)
access-keys-app = En cualquier lugar fuera de un campo de texto
access-keys-arm-view = Con el foco en la vista del brazo (haz clic en ella o llega con Tab)
access-keys-text = En un campo de texto
access-keys-widgets = Las teclas propias de los controles
access-keys-tab = Tab, Mayús+Tab
access-keys-tab-does = el control siguiente o el anterior, en el orden de la disposición
access-keys-press = Intro, Espacio
access-keys-press-does = pulsar el botón con el foco, marcar la casilla con el foco
access-keys-step = Flecha izquierda, Flecha derecha
access-keys-step-does = mover un paso el deslizador con el foco
access-keys-page = Re Pág, Av Pág
access-keys-page-does = mover el deslizador con el foco una décima parte de su recorrido
access-keys-ends = Inicio, Fin
access-keys-ends-does = los extremos del deslizador con el foco
access-keys-escape = Esc
access-keys-escape-does = salir de un campo de texto o del editor de la ley de control (donde Tab sangra); cerrar un menú
access-keys-apply = Ctrl+Intro
access-keys-apply-does = aplicar la ley de control del editor
access-keys-arrows = flechas
access-keys-arrows-does = en la vista del brazo, no actúan como teclas de la aplicación mientras la vista tiene el foco

## The page's overlay (access/dom.rs, access/mirror.rs)

# The landmark holding the page's accessible elements.
access-landmark = laboratorio fuzzyarm
# eframe's hidden text input, until a field is focused.
access-text-agent = entrada de texto del campo con el foco
# What a live region says of a named value.
access-live-named-value = { $name }: { $value }

## The arm view's turn, zoom and push; a plot's keys
access-key-turn-left = girar la vista a la izquierda (la de un brazo plano se desplaza)
access-key-turn-right = girar la vista a la derecha (la de un brazo plano se desplaza)
access-key-turn-up = girar la vista hacia arriba (la de un brazo plano se desplaza)
access-key-turn-down = girar la vista hacia abajo (la de un brazo plano se desplaza)
access-key-zoom-in = acercar
access-key-zoom-out = alejar
access-key-push-up = empujar hacia arriba la herramienta de la primera ejecución mientras se mantiene
access-key-push-down = empujar hacia abajo la herramienta de la primera ejecución mientras se mantiene
access-key-push-left = empujar a la izquierda la herramienta de la primera ejecución mientras se mantiene
access-key-push-right = empujar a la derecha la herramienta de la primera ejecución mientras se mantiene
access-keys-plot = Izquierda, Derecha, Inicio, Fin
access-keys-plot-does = en una gráfica con el foco: recorrer una centésima de la ventana hacia atrás o adelante, ir a su inicio, volver al instante en vivo
